#!/usr/bin/env python3
"""Write the reference model ``models/idm.pt`` (IDM as a contract TorchScript module)."""
from __future__ import annotations

import argparse
from pathlib import Path

from kidl_sumo.idm import IDMParameters, save_idm

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", type=Path, default=ROOT / "models" / "idm.pt")
    args = ap.parse_args()
    path = save_idm(args.out, IDMParameters())
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
