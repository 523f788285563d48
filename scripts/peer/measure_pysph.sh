#!/usr/bin/env bash
# Measure the issue-9 peer here: install PySPH from PyPI into a virtual environment of its
# own (not the project's), then sweep its Poiseuille example over resolution on one thread.
#   scripts/peer/measure_pysph.sh [out.csv] [N ...]
# Defaults: target/peer/pysph_poiseuille.csv, N = 10 15 20 30 40 60.
# Needs Python 3 with venv/pip and gcc; the PySPH build takes several minutes.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out="${1:-$root/target/peer/pysph_poiseuille.csv}"
shift || true
ns=("$@")
[ ${#ns[@]} -gt 0 ] || ns=(10 15 20 30 40 60)
venv="$root/target/peer/venv"
mkdir -p "$(dirname "$out")"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet "numpy>=2,<3" "cython>=3" mako cyarray "compyle>=0.8" pytools beaker setuptools wheel
  "$venv/bin/pip" install --quiet --no-build-isolation "pysph==1.0b2"
fi
export OMP_NUM_THREADS=1
"$venv/bin/python" "$here/pysph_poiseuille.py" "$out" "${ns[@]}"
echo "wrote $out"
