#!/usr/bin/env bash
# The farm test (ctest label `farm`): starts a one-node Slurm (scripts/slurm-local.sh),
# renders a batch of 7 scenes as a 3-task job array (each task picks its shard from
# SLURM_ARRAY_TASK_ID / _COUNT, no --shard), and checks that the union of the tasks' images
# equals a single-process batch pixel for pixel (idiff). Exit 77 (skipped) with the reason
# when Slurm cannot start here.
#   scripts/farm-test.sh GLINT_EXE WORK_DIR
set -euo pipefail

glint=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
# Seconds the array may take: 7 tiny scenes, 3 tasks; generous for a loaded machine.
readonly kArrayTimeout=180

rc=0
"$here/slurm-local.sh" start || rc=$?
if [ "$rc" -eq 77 ]; then exit 77; fi
[ "$rc" -eq 0 ] || { echo "farm-test: slurm-local.sh start failed ($rc)" >&2; exit 1; }
trap '"$here/slurm-local.sh" stop' EXIT
eval "$("$here/slurm-local.sh" env)"

rm -rf "$work"
mkdir -p "$work/sc/deep" "$work/logs"
cd "$work"
for i in 0 1 2 3 4 5 6; do
  f=sc/s$i.glint
  [ $((i % 2)) -eq 1 ] && f=sc/deep/t$i.glint
  cat >"$f" <<SCENE
glint 1
image { size 40 30 }
camera { position [0 0 3] }
light l point { position [$((i - 3)) 1 5] }
object o { icosphere 2  material { diffuse [0.5 0.5 0.5] specular [1 1 1] shininess 20 } }
SCENE
done

env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT "$glint" batch sc -o whole -q
job=$(sbatch --parsable --array=0-2 --output="$work/logs/task_%a.txt" \
  --chdir="$work" --wrap "'$glint' batch sc -o sharded --threads 1")
echo "farm-test: submitted array job $job"
for _ in $(seq $((kArrayTimeout * 2))); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.5
done
[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] || { echo "farm-test: array still running" >&2; exit 1; }
cat logs/task_*.txt

# Every task rendered its own shard (accounting is off in this setup: check the logs).
for t in 0 1 2; do
  grep -q "shard $((t + 1))/3 of 7 scenes" "logs/task_$t.txt" ||
    { echo "farm-test: task $t did not run shard $((t + 1))/3" >&2; exit 1; }
done
a=$(cd whole && find . -name '*.png' | sort)
b=$(cd sharded && find . -name '*.png' | sort)
[ "$a" = "$b" ] || { echo "farm-test: different files: $a vs $b" >&2; exit 1; }
[ "$(echo "$a" | wc -l)" -eq 7 ] || { echo "farm-test: expected 7 images: $a" >&2; exit 1; }
for f in $a; do
  idiff -q -fail 0 -failpercent 0 "whole/$f" "sharded/$f" >/dev/null ||
    { echo "farm-test: $f differs" >&2; exit 1; }
done
echo "farm-test: 7 images from a 3-task Slurm array equal the single-process batch"
