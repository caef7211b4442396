"""DLSM: Distinct Lattice Spring Model of desiccation shrinkage and cracking in fine-grained soil.

    import dlsm
    ds = dlsm.run_scene("config/scenes/demo.yaml")   # an xarray.Dataset
"""
from . import _core
from ._core import NumericalInstabilityError
from .api import run_scene
from .errors import SceneError
from .scene import load_scene
from .simulation import Simulation, build

__version__ = _core.__version__
__all__ = ["_core", "NumericalInstabilityError", "SceneError", "Simulation", "build",
           "load_scene", "run_scene", "__version__"]
