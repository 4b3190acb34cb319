"""kidl-sumo: KIDL car-following models driven inside SUMO through libsumo.

Public API (re-exported from private modules):

* :func:`load_model`, :class:`CarFollowingModel`, :class:`Domain`, :class:`ModelContractError`
  - the model contract (``kidl_sumo.model``).
"""
from .model import (CONTRACT_VERSION, CarFollowingModel, Domain, ModelCard, ModelContractError,
                    load_model, save_model)

__version__ = "0.1.0"

__all__ = ["CONTRACT_VERSION", "CarFollowingModel", "Domain", "ModelCard", "ModelContractError",
           "load_model", "save_model", "__version__"]
