"""``kidl-train sample | label | votes``: scenarios, the LLM teacher, and self-consistency votes.

Also runnable alone as ``python -m kidl_train.cli_labels`` (same subcommands).
"""
from __future__ import annotations

import argparse
import json
import logging
import sys
from pathlib import Path
from typing import Any

from kidl_sumo.files import write_json_atomic
from kidl_train.cli import UserError
from kidl_train.prompt import STYLES, get_prompt

log = logging.getLogger(__name__)


def _tn(text: list[str], name: str) -> dict[str, float]:
    try:
        mean, std, lo, hi = (float(x) for x in text)
    except ValueError as exc:
        raise UserError(f"--{name} needs four numbers MEAN STD LO HI") from exc
    return {"mean": mean, "std": std, "lo": lo, "hi": hi}


def cmd_sample(args: argparse.Namespace) -> int:
    """Draw scenarios and write them (CSV or Parquet)."""
    from kidl_train.scenarios import ScenarioConfig, sample_scenarios, write_scenarios

    base: dict[str, Any] = ScenarioConfig.from_toml(args.config).to_dict() if args.config else {}
    for k in ("n", "seed", "distribution", "sid_start"):
        val = getattr(args, k)
        if val is not None:
            base[k] = val
    for k in ("v", "s", "dv"):
        val = getattr(args, f"range_{k}")
        if val is not None:
            base[k] = _tn(val, k)
    try:
        cfg = ScenarioConfig.from_dict(base)
    except (TypeError, ValueError) as exc:
        raise UserError(f"bad scenario config: {exc}") from exc
    df = sample_scenarios(cfg)
    out = write_scenarios(df, args.out, cfg)
    print(f"wrote {len(df)} scenarios to {out} (seed {cfg.seed}, {cfg.distribution}); "
          f"v {df.v.mean():.2f}+-{df.v.std():.2f} m/s, s {df.s.mean():.2f}+-{df.s.std():.2f} m, "
          f"dv {df.dv.mean():.2f}+-{df.dv.std():.2f} m/s")
    return 0


def cmd_label(args: argparse.Namespace) -> int:
    """Ask the teacher for every (scenario, sample) not yet in the cache."""
    from kidl_train.scenarios import read_scenarios
    from kidl_train.teacher import TeacherConfig, TeacherError, cache_usage, label_scenarios

    if not args.verbose:
        logging.getLogger("httpx").setLevel(logging.WARNING)
    scen = read_scenarios(args.scenarios)
    if args.limit is not None:
        scen = scen.head(args.limit)
    try:
        extra = json.loads(args.extra_body) if args.extra_body else {}
    except json.JSONDecodeError as exc:
        raise UserError(f"--extra-body is not JSON: {exc}") from exc
    if not isinstance(extra, dict):
        raise UserError("--extra-body must be a JSON object")
    try:
        cfg = TeacherConfig(
            base_url=args.base_url, model=args.model, api_key_env=args.api_key_env,
            samples=args.samples, temperature=args.temperature, concurrency=args.concurrency,
            max_retries=args.max_retries, timeout_s=args.timeout, max_tokens=args.max_tokens,
            style=args.style, send_seed=not args.no_seed, retry_failed=not args.no_retry_failed,
            price_prompt_per_m=args.price_prompt, price_completion_per_m=args.price_completion,
            progress=not args.no_progress, extra_body=extra,
            abort_after_failures=args.abort_after_failures)
        summary = label_scenarios(scen, args.cache, cfg)
    except TeacherError as exc:
        raise UserError(str(exc)) from exc
    n_done, total = cache_usage(args.cache, cfg.model, summary.prompt_hash)
    cost = summary.cost
    print(f"teacher {cfg.model}, prompt {summary.prompt_hash} ({cfg.style}): "
          f"{summary.n_ok} answered, {summary.n_failed} failed, {summary.n_skipped} cached "
          f"before, {summary.n_retries} retries, {summary.elapsed_s:.1f} s "
          f"({summary.requests_per_s:.1f} req/s)")
    print(f"tokens this run: {summary.usage.prompt_tokens} prompt + "
          f"{summary.usage.completion_tokens} completion"
          + (f", estimated cost {cost:.4f}" if cost is not None else ""))
    tcost = total.cost(cfg.price_prompt_per_m, cfg.price_completion_per_m)
    print(f"cache {args.cache}: {n_done}/{summary.n_keys} keys answered; tokens "
          f"{total.prompt_tokens} + {total.completion_tokens}"
          + (f", estimated cost {tcost:.4f}" if tcost is not None else ""))
    if summary.errors:
        print("failures: " + ", ".join(f"{k} x{v}" for k, v in sorted(summary.errors.items())))
    return 0 if summary.n_failed == 0 else 1


def cmd_votes(args: argparse.Namespace) -> int:
    """Parse a label file, vote per scenario, print the statistics, write the voted table."""
    from kidl_train.recorded import load_labels, parse_stats
    from kidl_train.voting import label_set_hash, majority_vote, vote_stats

    kw: dict[str, Any] = {}
    if args.model:
        kw["model"] = args.model
    if args.prompt_hash and args.style:
        raise UserError("give --prompt-hash or --style, not both")
    if args.prompt_hash:
        kw["prompt_hash"] = args.prompt_hash
    elif args.style:
        kw["prompt_hash"] = get_prompt(args.style).hash
    samples = load_labels(args.labels, **kw)
    ps = parse_stats(samples)
    votes = majority_vote(samples, resolution=args.resolution)
    vs = vote_stats(samples, votes)
    lhash = label_set_hash(votes)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    if out.suffix == ".parquet":
        votes.to_parquet(out, index=False)
    elif out.suffix == ".csv":
        votes.to_csv(out, index=False)
    else:
        raise UserError(f"{out}: output must end in .csv or .parquet")
    a = samples.attrs
    print(f"labels {args.labels}: teacher {a.get('teacher')}, prompt {a.get('prompt_hash')}, "
          f"style {','.join(sorted(samples['style'].unique()))}")
    print(f"answers {ps.n_total}: parsed {ps.n_parsed} ({100 * ps.parse_rate:.2f}%), "
          f"unparseable {ps.n_unparseable}, non-finite {ps.n_nonfinite}, failed requests "
          f"{ps.n_missing}, clipped to +-5 m/s^2 {ps.n_clipped}")
    print(f"scenarios {vs.n_scenarios}: voted {vs.n_voted} (bin {args.resolution} m/s^2), "
          f"mean agreement {vs.mean_agreement:.3f}, unanimous {100 * vs.unanimous_share:.1f}%, "
          f"ties broken {vs.n_ties}")
    print("winning-bin size: " + ", ".join(f"{k}: {v}" for k, v in
                                            vs.agreement_distribution.items()))
    print(f"hallucinations (> {vs.hallucination_threshold:g} m/s^2 from the vote): "
          f"{vs.n_hallucinations} of {vs.n_valid} samples ({100 * vs.hallucination_rate:.2f}%)")
    print(f"wrote {len(votes)} voted labels to {out} (label-set hash {lhash})")
    if args.stats_json:
        write_json_atomic(Path(args.stats_json), {
            "labels": str(args.labels), "teacher": a.get("teacher"),
            "prompt_hash": a.get("prompt_hash"), "parse": ps.to_dict(),
            "votes": vs.to_dict(), "resolution": args.resolution,
            "label_set_hash": lhash}, indent=2)
    return 0


def register(subparsers: Any) -> None:
    """Add ``sample``, ``label`` and ``votes`` to the ``kidl-train`` parser."""
    p = subparsers.add_parser("sample", help="draw car-following scenarios (truncated normals)")
    p.add_argument("--out", required=True, help="scenario table, .csv or .parquet")
    p.add_argument("--n", type=int, default=None, help="number of scenarios (default 2000)")
    p.add_argument("--seed", type=int, default=None, help="random seed (default 20261213)")
    p.add_argument("--distribution", choices=("truncnorm", "uniform"), default=None)
    p.add_argument("--sid-start", type=int, default=None, help="first scenario id")
    p.add_argument("--config", help="TOML file with ScenarioConfig fields ([scenarios] table)")
    for k, unit in (("v", "m/s"), ("s", "m"), ("dv", "m/s")):
        p.add_argument(f"--{k}", dest=f"range_{k}", nargs=4, metavar=("MEAN", "STD", "LO", "HI"),
                       help=f"truncated normal of {k} [{unit}]")
    p.set_defaults(func=cmd_sample)

    p = subparsers.add_parser("label", help="ask an OpenAI-compatible LLM for labels (cached)")
    p.add_argument("--scenarios", required=True, help="scenario table (.csv/.parquet)")
    p.add_argument("--base-url", required=True,
                   help="endpoint root, e.g. https://api.deepseek.com/v1 or "
                        "http://127.0.0.1:11434/v1")
    p.add_argument("--model", required=True, help="model name the endpoint knows")
    p.add_argument("--api-key-env", default=None,
                   help="NAME of the environment variable holding the API key")
    p.add_argument("--cache", required=True, help="append-only JSONL cache of answers")
    p.add_argument("--samples", type=int, default=5, help="answers per scenario")
    p.add_argument("--temperature", type=float, default=0.7)
    p.add_argument("--concurrency", type=int, default=8, help="requests in flight")
    p.add_argument("--style", choices=STYLES, default="normal", help="driver style of the prompt")
    p.add_argument("--max-retries", type=int, default=6)
    p.add_argument("--timeout", type=float, default=120.0, help="per-request timeout [s]")
    p.add_argument("--max-tokens", type=int, default=None)
    p.add_argument("--price-prompt", type=float, default=None, metavar="PER_1M",
                   help="price per 1M prompt tokens, for the cost estimate")
    p.add_argument("--price-completion", type=float, default=None, metavar="PER_1M",
                   help="price per 1M completion tokens")
    p.add_argument("--abort-after-failures", type=int, default=20, metavar="N",
                   help="stop after N failed requests in a row (0: never)")
    p.add_argument("--limit", type=int, default=None, help="label only the first N scenarios")
    p.add_argument("--extra-body", default=None,
                   help='JSON object merged into each request, e.g. \'{"top_p": 0.95}\'')
    p.add_argument("--no-seed", action="store_true", help="do not send a per-sample seed")
    p.add_argument("--no-retry-failed", action="store_true",
                   help="skip keys that failed in an earlier run instead of retrying them")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_label)

    p = subparsers.add_parser("votes", help="parse labels, majority-vote, print statistics")
    p.add_argument("labels", help="label cache (.jsonl) or recorded set (.jsonl.gz)")
    p.add_argument("--out", required=True, help="voted table, .csv or .parquet")
    p.add_argument("--resolution", type=float, default=0.1, help="vote bin width [m/s^2]")
    p.add_argument("--model", default=None, help="pick one teacher of a mixed cache")
    p.add_argument("--prompt-hash", default=None, help="pick one prompt of a mixed cache")
    p.add_argument("--style", choices=STYLES, default=None,
                   help="pick one driver style (prompt v1) of a mixed cache")
    p.add_argument("--stats-json", default=None, help="also write the statistics as JSON")
    p.set_defaults(func=cmd_votes)


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``python -m kidl_train.cli_labels`` (the ``kidl-train`` entry point)."""
    from kidl_train.cli import main as cli_main

    return cli_main(argv)


if __name__ == "__main__":
    sys.exit(main())
