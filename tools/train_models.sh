#!/usr/bin/env bash
# Train every shipped KIDL model from the repository's label sets (data/labels), one command per
# model, then write their stability reports and PNGs. The label sets, weights and the domain
# of each fit are in its config (configs/kidl.toml: v1 + uniform + wide over the whole traffic
# domain; configs/kidl_cautious.toml / kidl_aggressive.toml: the style sets).
# Usage: tools/train_models.sh [basic random consist mono kidl cautious aggressive stability]
# (no argument: all). Run from anywhere; KIDL_TRAIN overrides the command (default: python -m
# kidl_train.cli with this checkout on PYTHONPATH).
set -euo pipefail
cd "$(dirname "$0")/.."
export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}"
KT=${KIDL_TRAIN:-python -m kidl_train.cli}
CFG=(--config configs/kidl.toml --no-progress)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(basic random consist mono kidl cautious aggressive stability)
for t in "${targets[@]}"; do
  case "$t" in
    basic|random|consist|mono)
                $KT fit --variant "$t" --out "models/kidl-$t.pt" "${CFG[@]}" ;;
    kidl)       $KT fit --variant kidl --out models/kidl.pt "${CFG[@]}" ;;
    cautious|aggressive)
                $KT fit --variant kidl --out "models/kidl-$t.pt" \
                  --config "configs/kidl_$t.toml" --no-progress ;;
    stability)
      for m in kidl kidl-mono kidl-consist kidl-random kidl-basic kidl-cautious kidl-aggressive; do
        [ -f "models/$m.pt" ] && $KT stability "models/$m.pt" --out reports/stability
      done
      python -c 'import json, pathlib; from kidl_train.stability_plots import plot_margins_overlay
d = pathlib.Path("reports/stability"); names = ["kidl", "kidl-mono", "kidl-consist", "kidl-random", "kidl-basic", "kidl-cautious", "kidl-aggressive"]
print(plot_margins_overlay({n: json.loads((d / f"{n}_stability.json").read_text()) for n in names if (d / f"{n}_stability.json").exists()}, d / "margins_all.png"))' ;;
    *) echo "unknown target $t" >&2; exit 2 ;;
  esac
done
