"""kidl-sumo: KIDL car-following models driven inside SUMO through libsumo.

Public API (re-exported from private modules):

* :func:`load_model`, :class:`CarFollowingModel`, :class:`Domain`, :class:`ModelContractError`
  - the model contract (``kidl_sumo.model``);
* :func:`attach`, :class:`KidlPlugin`, :class:`PluginStats` - drive the KIDL vehicles of a
  libsumo/traci simulation someone else runs (``kidl_sumo.plugin``, docs/plugin_api.md).
"""
from .model import (CONTRACT_VERSION, CarFollowingModel, Domain, ModelCard, ModelContractError,
                    load_model, save_model)
from .plugin import KidlPlugin, PluginStats, attach

__version__ = "0.1.0"

__all__ = ["CONTRACT_VERSION", "CarFollowingModel", "Domain", "KidlPlugin", "ModelCard",
           "ModelContractError", "PluginStats", "attach", "load_model", "save_model",
           "__version__"]
