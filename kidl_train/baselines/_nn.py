"""DNN and PIDL baselines (Mo, Shi and Di 2021): an MLP on ``[v, s, dv]`` -> acceleration.

* DNN: trained on the observed accelerations of the training split (MSE), early stopping on
  the validation split's acceleration MSE.
* PIDL: the same network with a physics loss, ``L = alpha * MSE(f(x), a_obs) +
  (1 - alpha) * MSE(f(x_c), IDM(x_c; theta))`` where ``x_c`` are collocation points drawn
  uniformly over the training data's box each step and ``theta`` the IDM parameters, learned
  jointly (log-parametrised), starting from the dataset's calibrated IDM. ``alpha`` is chosen
  on the validation split by replay spacing RMSE.
"""
from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field

import numpy as np
import torch
from torch import nn

from kidl_sumo.idm import NUMERICAL_EPS, IDMParameters
from kidl_sumo.model import Domain

from ..replay import Driver, simulate
from ..trajectories import PairBatch

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class MLPConfig:
    """Network and optimiser settings shared by DNN and PIDL."""

    hidden: tuple[int, ...] = (64, 64)  # hidden layer widths
    lr: float = 1e-3  # Adam learning rate
    batch_size: int = 512
    max_epochs: int = 30
    patience: int = 4  # epochs without validation improvement before stopping
    sample_stride: int = 2  # use every k-th sample (10 Hz samples are strongly correlated)
    seed: int = 0


@dataclass(frozen=True)
class PIDLConfig:
    """PIDL physics-loss settings."""

    alphas: tuple[float, ...] = (0.3, 0.5, 0.7)  # data-loss weights tried, chosen on validation
    n_collocation: int = 512  # collocation points per step
    learn_idm: bool = True  # learn the IDM parameters jointly with the network


@dataclass
class NNResult:
    """A trained network (TorchScript-ready module), its domain and validation figures."""

    module: nn.Module
    domain: Domain
    val_mse: float  # validation acceleration MSE [(m/s^2)^2]
    val_rmse: float  # validation replay spacing RMSE [m]
    epochs: int
    seconds: float
    settings: dict = field(default_factory=dict)


class MLPModule(nn.Module):
    """``forward(x[N, 3] = [v, s, dv]) -> a[N]`` [m/s^2]; input standardisation inside."""

    def __init__(self, mean: np.ndarray, std: np.ndarray, hidden: tuple[int, ...]) -> None:
        super().__init__()
        self.register_buffer("mean", torch.as_tensor(mean, dtype=torch.float32))
        self.register_buffer("std", torch.as_tensor(std, dtype=torch.float32))
        layers: list[nn.Module] = []
        width = 3
        for h in hidden:
            layers += [nn.Linear(width, h), nn.Tanh()]
            width = h
        layers.append(nn.Linear(width, 1))
        self.net = nn.Sequential(*layers)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.net((x - self.mean) / self.std).squeeze(-1)


def _samples(batch: PairBatch, stride: int) -> tuple[np.ndarray, np.ndarray]:
    """Rows ``[v, s, dv]`` and observed accelerations of every ``stride``-th recorded sample."""
    m = batch.mask.copy()
    m[:, np.arange(m.shape[1]) % stride != 0] = False
    v = batch.v_follower[m]
    x = np.column_stack([v, batch.spacing[m], v - batch.v_leader[m]])
    return x, batch.a_follower[m]


def data_domain(batch: PairBatch) -> Domain:
    """The box ``[min, max]`` of the training states ``[v, s, dv]`` (the baselines' domain)."""
    x, _ = _samples(batch, 1)
    lo, hi = x.min(axis=0), x.max(axis=0)
    hi = np.maximum(hi, lo + 1e-3)
    return Domain(v=(float(lo[0]), float(hi[0])), s=(float(lo[1]), float(hi[1])),
                  dv=(float(lo[2]), float(hi[2])))


def module_driver(module: nn.Module, domain: Domain | None = None, name: str = "nn") -> Driver:
    """A replay :class:`Driver` for a float32 torch module, clamped into ``domain``."""

    def rows(x: np.ndarray) -> np.ndarray:
        with torch.inference_mode():
            return module(torch.from_numpy(x.astype(np.float32))).double().numpy()

    return Driver(rows, name=name, lower=None if domain is None else domain.lower,
                  upper=None if domain is None else domain.upper)


class _IDMTorch(nn.Module):
    """IDM with log-parametrised, optionally learnable parameters (as kidl_sumo.idm)."""

    def __init__(self, p: IDMParameters, learn: bool) -> None:
        super().__init__()
        raw = torch.log(torch.tensor([p.v0, p.T, p.s0, p.a, p.b], dtype=torch.float32))
        self.log_p = nn.Parameter(raw, requires_grad=learn)
        self.delta = float(p.delta)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        v0, T, s0, a, b = torch.exp(self.log_p)
        v, s, dv = x[:, 0], x[:, 1], x[:, 2]
        s_star = s0 + torch.clamp(v * T + v * dv / (2.0 * torch.sqrt(a * b)), min=0.0)
        gap = torch.clamp(s, min=NUMERICAL_EPS)
        return a * (1.0 - torch.pow(v / v0, self.delta) - (s_star / gap) ** 2)

    def params(self) -> dict[str, float]:
        vals = torch.exp(self.log_p).detach().tolist()
        return dict(zip(("v0", "T", "s0", "a", "b"), vals))


def _fit(train: PairBatch, val: PairBatch, cfg: MLPConfig, alpha: float = 1.0,
         idm: IDMParameters | None = None, pidl: PIDLConfig | None = None) -> NNResult:
    """Train one network; ``alpha < 1`` with ``idm`` adds the PIDL physics loss."""
    t0 = time.perf_counter()
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    xtr, ytr = _samples(train, cfg.sample_stride)
    xva, yva = _samples(val, cfg.sample_stride)
    domain = data_domain(train)
    model = MLPModule(xtr.mean(axis=0), xtr.std(axis=0) + 1e-6, cfg.hidden)
    phys = _IDMTorch(idm, pidl.learn_idm) if (idm is not None and pidl is not None
                                               and alpha < 1.0) else None
    params = list(model.parameters()) + ([phys.log_p] if phys is not None and
                                         phys.log_p.requires_grad else [])
    opt = torch.optim.Adam(params, lr=cfg.lr)
    Xtr, Ytr = torch.from_numpy(xtr.astype(np.float32)), torch.from_numpy(ytr.astype(np.float32))
    Xva, Yva = torch.from_numpy(xva.astype(np.float32)), torch.from_numpy(yva.astype(np.float32))
    lo = torch.from_numpy(domain.lower.astype(np.float32))
    span = torch.from_numpy((domain.upper - domain.lower).astype(np.float32))
    best, best_state, bad, epoch = math.inf, None, 0, 0
    n = len(Xtr)
    for epoch in range(1, cfg.max_epochs + 1):
        model.train()
        perm = torch.from_numpy(rng.permutation(n))
        for i in range(0, n, cfg.batch_size):
            j = perm[i:i + cfg.batch_size]
            loss = torch.mean((model(Xtr[j]) - Ytr[j]) ** 2)
            if phys is not None:
                xc = lo + span * torch.rand(pidl.n_collocation, 3)
                loss = alpha * loss + (1 - alpha) * torch.mean((model(xc) - phys(xc)) ** 2)
            opt.zero_grad()
            loss.backward()
            opt.step()
        model.eval()
        with torch.no_grad():
            v_mse = float(torch.mean((model(Xva) - Yva) ** 2))
        if v_mse < best - 1e-6:
            best, bad = v_mse, 0
            best_state = {k: t.clone() for k, t in model.state_dict().items()}
        else:
            bad += 1
            if bad >= cfg.patience:
                break
    if best_state is not None:
        model.load_state_dict(best_state)
    model.eval()
    sim = simulate(val, module_driver(model, domain))
    settings = {"hidden": list(cfg.hidden), "lr": cfg.lr, "batch_size": cfg.batch_size,
                "sample_stride": cfg.sample_stride, "seed": cfg.seed, "alpha": alpha}
    if phys is not None:
        settings["idm_start"] = {k: getattr(idm, k) for k in ("v0", "T", "s0", "a", "b")}
        settings["idm_learned"] = phys.params()
    return NNResult(module=model, domain=domain, val_mse=best,
                    val_rmse=float(sim.pooled_spacing_rmse()), epochs=epoch,
                    seconds=time.perf_counter() - t0, settings=settings)


def train_dnn(train: PairBatch, val: PairBatch, cfg: MLPConfig = MLPConfig()) -> NNResult:
    """DNN baseline: MLP fitted to observed accelerations, early-stopped on validation."""
    res = _fit(train, val, cfg)
    log.info("DNN trained in %.1f s (%d epochs): val MSE %.4f, val spacing RMSE %.3f m",
             res.seconds, res.epochs, res.val_mse, res.val_rmse)
    return res


def train_pidl(train: PairBatch, val: PairBatch, idm: IDMParameters,
               cfg: MLPConfig = MLPConfig(), pidl: PIDLConfig = PIDLConfig()) -> NNResult:
    """PIDL baseline: one network per ``alpha``; the lowest validation spacing RMSE wins."""
    results = [_fit(train, val, cfg, alpha=a, idm=idm, pidl=pidl) for a in pidl.alphas]
    best = min(results, key=lambda r: r.val_rmse if math.isfinite(r.val_rmse) else math.inf)
    best.settings["alpha_scores"] = {str(r.settings["alpha"]): r.val_rmse for r in results}
    log.info("PIDL trained (%s): alpha %.2f, val spacing RMSE %.3f m", best.settings[
        "alpha_scores"], best.settings["alpha"], best.val_rmse)
    return best
