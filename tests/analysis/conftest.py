from types import SimpleNamespace

import pytest

from dlsm.analysis.present.figures import fig03, fig08, fig09, fig10, fig11
from dlsm.analysis.study.claims import evaluate_claims

from .runs import MOULD, RATIOS, SEEDS, SPACINGS, THREE_D, aggregate, run


@pytest.fixture(scope="session")
def data(tmp_path_factory):
    """The four paper studies in miniature (free 3D bar, bar swept in random ratio, 3D plate, 2D
    plate swept in spacing): run files and their study datasets, made once for every test here."""
    d = tmp_path_factory.mktemp("runs")
    bar = {(r, s): run(d / f"bar_{r}_{s}.nc", **{"heterogeneity.random_ratio": r, "seed": s})
           for r in RATIOS for s in SEEDS}
    free = [run(d / f"free_{s}.nc", seed=s, **THREE_D, **{"restraint.base.region": "none", "output.frames": 4})
            for s in SEEDS]
    plate = {(0, s): run(d / f"plate_{s}.nc", seed=s, **THREE_D, **MOULD,
                         **{"geometry.length": 0.03, "geometry.width": 0.03}) for s in (1, 2, 3, 4)}
    sizes = {(sp, s): run(d / f"size_{sp}_{s}.nc", seed=s, **MOULD, **{"geometry.length": 0.036,
                          "geometry.width": 0.036, "geometry.spacing": sp}) for sp in SPACINGS for s in SEEDS}
    datasets = {
        "free": aggregate("free_bar", "", "case", {(0, s): p for s, p in zip(SEEDS, free)}),
        "bar": aggregate("restrained_bar", "heterogeneity.random_ratio", "random_ratio", bar),
        "plate": aggregate("plate_3d", "", "case", plate),
        "sizes": aggregate("plate_2d", "geometry.spacing", "spacing", sizes),
    }
    return SimpleNamespace(dir=d, bar=bar, free=free, plate=list(plate.values()), sizes=sizes, datasets=datasets)


@pytest.fixture(scope="session")
def claims(data):
    """Claims C1-C9 decided on the studies of `data`."""
    ds = data.datasets
    return evaluate_claims(ds["free"], ds["bar"], ds["plate"], ds["sizes"], free_runs=data.free)


@pytest.fixture(scope="session")
def figures(data):
    """The paper figures of `data`, written: {figure id: [pdf, png]}."""
    out = data.dir / "figures"
    ds = data.datasets
    return {
        "fig03": fig03(data.free, out / "fig03"),
        "fig08": fig08(data.free[0], out / "fig08"),
        "fig09": fig09({r: data.bar[r, 1] for r in RATIOS}, ds["bar"], out / "fig09"),
        "fig10": fig10(data.plate, ds["plate"], out / "fig10"),
        "fig11": fig11({sp: data.sizes[sp, 1] for sp in SPACINGS}, ds["sizes"], out / "fig11"),
    }
