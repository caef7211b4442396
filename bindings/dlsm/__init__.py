"""DLSM: Distinct Lattice Spring Model of desiccation shrinkage and cracking in fine-grained soil.

    import dlsm
    ds = dlsm.run_scene("config/scenes/demo.yaml")   # an xarray.Dataset
"""
import os

# HDF5 refuses to open a NetCDF file another process holds (a running workflow job, a notebook)
# unless file locking is off; set once here for every reader and writer of the package.
os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")

from . import _core  # noqa: E402
from ._core import NumericalInstabilityError  # noqa: E402
from .api import run_scene
from .errors import SceneError
from .scene import Scene, load_scene
from .simulation import Simulation, build

__version__ = _core.__version__
__all__ = ["_core", "NumericalInstabilityError", "SceneError", "Simulation", "build",
           "load_scene", "run_scene", "Scene", "__version__"]
