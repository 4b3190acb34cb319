"""Batch sweeps: a grid of runs (scenario x model x KIDL share x demand scale x seed x SUMO
options), each in its own process, resumable, with one results table.

Four rooms: :mod:`.grid` (the TOML, the runs and their ids), :mod:`.rewrite` (the per-run
scenario copy), :mod:`.executor` (one run; local processes or Ray), :mod:`.store` (the sweep
folder: runs, failures, lock, results table); :mod:`.measure` reads SUMO's outputs and
:mod:`.run` ties them together in :func:`run_sweep`.

Resumability: a run executes in ``OUT/.tmp/RUN_ID-PID-XXXXXX/`` and its folder is renamed to
``OUT/runs/RUN_ID`` only once its summary.json is complete (rename is atomic), so a folder in
``runs/`` is always a finished run and is skipped next time; killing the sweep at any moment
loses only the runs in flight (its workers die with it). A run id hashes every setting and the
content of every file the run reads (.sumocfg, net, routes, additionals, models): an edited
input is run again.

The KIDL share of a run is applied to a copy of the scenario: in every ``vTypeDistribution``
that mixes KIDL vTypes (``<param key="kidl.model">``) and other vTypes, the KIDL members'
probabilities are scaled to sum to the share and the others to ``1 - share`` (relative weights
within each group are kept). Demand scale is SUMO's ``--scale``.
"""
from .executor import Executor, execute_run, local_executor, ray_executor
from .grid import (SCENARIO_FAILSAFE, SCENARIO_MODEL, GridConfig, MeasureConfig, RunSpec,
                   SweepConfig, expand, input_fingerprint, load_sweep, model_fingerprint)
from .measure import measures, parse_edgedata, parse_tripinfo
from .rewrite import (EDGEDATA_PERIOD, kidl_share_of, prepare_scenario, set_kidl_share,
                      set_vtype_shares)
from .run import SweepOutcome, run_sweep
from .store import (FAILED_DIR, LOCK_FILE, RESULT_COLUMNS, RESULTS_FILE, RUN_LOG, RUNS_DIR,
                    collect_rows, is_complete, sweep_lock, write_results)

__all__ = ["EDGEDATA_PERIOD", "FAILED_DIR", "LOCK_FILE", "RESULT_COLUMNS", "RESULTS_FILE",
           "RUN_LOG", "RUNS_DIR", "SCENARIO_FAILSAFE", "SCENARIO_MODEL", "Executor",
           "GridConfig", "MeasureConfig", "RunSpec", "SweepConfig", "SweepOutcome",
           "collect_rows", "execute_run", "expand", "input_fingerprint", "is_complete",
           "kidl_share_of", "load_sweep", "local_executor", "measures", "model_fingerprint",
           "parse_edgedata", "parse_tripinfo", "prepare_scenario", "ray_executor", "run_sweep",
           "set_kidl_share", "set_vtype_shares", "sweep_lock", "write_results"]
