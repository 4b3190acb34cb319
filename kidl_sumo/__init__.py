"""kidl-sumo: KIDL car-following models driven inside SUMO through libsumo.

Public API (re-exported from private modules):

* :func:`load_model`, :func:`read_card`, :func:`save_model`, :class:`CarFollowingModel`,
  :class:`Domain`, :class:`ModelContractError`, :class:`ModelOutputError` - the model
  contract (``kidl_sumo.model``; ``.pt`` TorchScript and ``.pt2`` torch.export files).
"""
from .model import (CONTRACT_VERSION, CarFollowingModel, Domain, ModelCard, ModelContractError,
                    ModelOutputError, load_model, read_card, save_model)

__version__ = "0.1.0"

__all__ = ["CONTRACT_VERSION", "CarFollowingModel", "Domain", "ModelCard", "ModelContractError",
           "ModelOutputError", "load_model", "read_card", "save_model", "__version__"]
