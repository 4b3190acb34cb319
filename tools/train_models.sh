#!/usr/bin/env bash
# Train the shipped KIDL models from the shared label sets (one command per model), then write
# their stability reports and PNGs. Usage: tools/train_models.sh [basic random consist mono kidl
# cautious aggressive stability]   (no argument: all). Run from the repository root.
set -euo pipefail
cd "$(dirname "$0")/.."
KT=${KIDL_TRAIN:-kidl-train}
LABELS=${KIDL_LABELS_DIR:-data/labels}
V1="$LABELS/llm_labels_v1.jsonl.gz"
# the uniform coverage set joins every normal-style fit (measured choice, docs/trainer.md);
# the style sets are trained alone (the coverage set is normal style and styles never mix)
UNI=(--extra-labels "$LABELS/llm_labels_uniform_v1.jsonl.gz")
CFG=(--config configs/kidl.toml --no-progress)
PCFG=(--config configs/kidl_profiles.toml --no-progress)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(basic random consist mono kidl cautious aggressive stability)
for t in "${targets[@]}"; do
  case "$t" in
    basic)      $KT fit --variant basic --labels "$V1" "${UNI[@]}" --out models/kidl-basic.pt "${CFG[@]}" ;;
    random)     $KT fit --variant random --labels "$V1" "${UNI[@]}" --out models/kidl-random.pt "${CFG[@]}" ;;
    consist)    $KT fit --variant consist --labels "$V1" "${UNI[@]}" --out models/kidl-consist.pt "${CFG[@]}" ;;
    mono)       $KT fit --variant mono --labels "$V1" "${UNI[@]}" --out models/kidl-mono.pt "${CFG[@]}" ;;
    kidl)       $KT fit --variant kidl --labels "$V1" "${UNI[@]}" --out models/kidl.pt "${CFG[@]}" ;;
    cautious)   $KT fit --variant kidl --labels "$LABELS/llm_labels_cautious_v1.jsonl.gz" \
                  --out models/kidl-cautious.pt "${PCFG[@]}" ;;
    aggressive) $KT fit --variant kidl --labels "$LABELS/llm_labels_aggressive_v1.jsonl.gz" \
                  --out models/kidl-aggressive.pt "${PCFG[@]}" ;;
    stability)
      for m in kidl kidl-mono kidl-consist kidl-random kidl-basic kidl-cautious kidl-aggressive; do
        [ -f "models/$m.pt" ] && $KT stability "models/$m.pt" --out reports/stability
      done ;;
    *) echo "unknown target $t" >&2; exit 2 ;;
  esac
done
