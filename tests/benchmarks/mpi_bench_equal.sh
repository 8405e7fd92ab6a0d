#!/usr/bin/env bash
# `mpirun -np 2 unipoint bench` must write the same bytes as one process: episodes.csv, every
# table, report.md and its figures (manifest.json differs by design: wall time, ranks).
#   mpi_bench_equal.sh UNIPOINT MPIEXEC PROTOCOL.yaml WORK_DIR
set -euo pipefail
unipoint="$1" mpiexec="$2" protocol="$3" work="$4"
rm -rf "$work"
mkdir -p "$work"

"$unipoint" bench --protocol "$protocol" --threads 1 --out "$work/one" >/dev/null
"$mpiexec" -np 2 --oversubscribe "$unipoint" bench --protocol "$protocol" --threads 1 \
  --out "$work/two" >/dev/null

status=0
# the ranks really were shards: each wrote its own part
for f in episodes.shard-0-of-2.csv episodes.shard-1-of-2.csv; do
  if [ ! -s "$work/two/$f" ]; then echo "FAILED: $f missing: the ranks did not shard" >&2; status=1; fi
done
grep -q '"mpi_ranks": 2' "$work/two/manifest.json" || { echo "FAILED: manifest lacks mpi_ranks 2" >&2; status=1; }
for f in $(cd "$work/one" && ls episodes.csv *.csv *.md *.svg | sort -u); do
  if ! cmp -s "$work/one/$f" "$work/two/$f"; then
    echo "FAILED: $f differs between 1 process and 2 MPI ranks" >&2
    diff "$work/one/$f" "$work/two/$f" | head -20 >&2 || true
    status=1
  else
    echo "same bytes: $f"
  fi
done
ls "$work/one"/*.svg >/dev/null 2>&1 || { echo "FAILED: no figures written" >&2; status=1; }
[ "$status" = 0 ] && echo "mpi bench: 2 ranks == 1 process"
exit "$status"
