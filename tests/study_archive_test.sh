#!/usr/bin/env bash
# scripts/study_archive carries a batch across machines: a batch's finished
# runs, saved and restored into a fresh folder, are taken as finished by
# --resume (nothing re-runs) and give the same summary and curves; an
# unfinished run is saved only with --with-partial, whole, and replaced by
# its finished files once it finishes.
#   tests/study_archive_test.sh SQUAMA SOURCE_DIR
set -euo pipefail
squama=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sweep="$src/projects/sweeps/spin_smoke.toml"
"$squama" batch "$sweep" --out "$tmp/a" --jobs 2 > "$tmp/a.log" 2>&1 || { echo "FAIL: the batch"; cat "$tmp/a.log"; exit 1; }
# An unfinished run: its run.json says so.
mkdir -p "$tmp/a/runs/three_link_spin/unfinished_s9"
echo '{"finished": false}' > "$tmp/a/runs/three_link_spin/unfinished_s9/run.json"
echo '{}' > "$tmp/a/runs/three_link_spin/unfinished_s9/checkpoint.json"
"$src/scripts/study_archive" save "$tmp/a" "$tmp/archive"
[ ! -e "$tmp/archive/runs/three_link_spin/unfinished_s9" ] || { echo "FAIL: an unfinished run was saved"; exit 1; }
"$src/scripts/study_archive" save --with-partial "$tmp/a" "$tmp/partial"
[ -f "$tmp/partial/runs/three_link_spin/unfinished_s9/checkpoint.json" ] || { echo "FAIL: --with-partial left out a checkpoint"; exit 1; }
echo '{"finished": true}' > "$tmp/a/runs/three_link_spin/unfinished_s9/run.json"
"$src/scripts/study_archive" save --with-partial "$tmp/a" "$tmp/partial"
[ ! -e "$tmp/partial/runs/three_link_spin/unfinished_s9/checkpoint.json" ] || { echo "FAIL: a finished run kept its checkpoint"; exit 1; }
rm -rf "$tmp/a/runs/three_link_spin/unfinished_s9" "$tmp/partial"
[ ! -e "$tmp/archive/runs/three_link_spin/trust_region_s1/final_policy.json" ] || { echo "FAIL: kept a file it should not"; exit 1; }
"$src/scripts/study_archive" restore "$tmp/archive" "$tmp/b"
"$squama" batch "$sweep" --out "$tmp/b" --resume --jobs 2 > "$tmp/b.log" 2>&1 || { echo "FAIL: the resumed batch"; cat "$tmp/b.log"; exit 1; }
grep -q "every run already finished" "$tmp/b.log" || { echo "FAIL: the restored runs ran again"; cat "$tmp/b.log"; exit 1; }
# summary.csv without the wall time and folder columns, curves.csv whole.
diff <(cut -d, -f1-7 "$tmp/a/summary.csv") <(cut -d, -f1-7 "$tmp/b/summary.csv") || { echo "FAIL: summary differs"; exit 1; }
diff "$tmp/a/curves.csv" "$tmp/b/curves.csv" || { echo "FAIL: curves differ"; exit 1; }
# A restore never overwrites a run the target already has.
echo '{"finished": true, "marker": 1}' > "$tmp/b/runs/three_link_spin/bo_s1/run.json"
"$src/scripts/study_archive" restore "$tmp/archive" "$tmp/b" > /dev/null
grep -q marker "$tmp/b/runs/three_link_spin/bo_s1/run.json" || { echo "FAIL: restore overwrote a run"; exit 1; }
echo "study_archive: save, restore and resume agree"
