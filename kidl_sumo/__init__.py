"""kidl-sumo: KIDL car-following models driven inside SUMO through libsumo.

Public API (re-exported from private modules):

* :func:`load_model`, :func:`read_card`, :func:`save_model`, :class:`CarFollowingModel`,
  :class:`Domain`, :class:`ModelContractError`, :class:`ModelOutputError` - the model
  contract (``kidl_sumo.model``; ``.pt`` TorchScript and ``.pt2`` torch.export files);
* :func:`attach`, :class:`KidlPlugin`, :class:`PluginStats` - drive the KIDL vehicles of a
  libsumo/traci simulation someone else runs (``kidl_sumo.plugin``, docs/plugin_api.md).
"""
from .model import (CONTRACT_VERSION, CarFollowingModel, Domain, ModelCard, ModelContractError,
                    ModelOutputError, load_model, read_card, save_model)
from .plugin import KidlPlugin, PluginStats, attach

__version__ = "0.1.0"

__all__ = ["CONTRACT_VERSION", "CarFollowingModel", "Domain", "KidlPlugin", "ModelCard",
           "ModelContractError", "ModelOutputError", "PluginStats", "attach", "load_model",
           "read_card", "save_model", "__version__"]
