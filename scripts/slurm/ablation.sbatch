#!/usr/bin/env bash
#SBATCH --job-name=pushr-ablation
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
# The ablation study on a Slurm cluster: a job array of `pushr ablation --shard K/N` runs and a merge job
# that starts once every shard has succeeded (afterok) and writes the study a single run writes.
#
# Submit (from a login node, with pushr on PATH or PUSHR=/path/to/pushr):
#   scripts/slurm/ablation.sbatch SCENARIO_DIR OUT_DIR [SHARDS]
# Settings from the environment: TRIALS (100), SEED (1), ALGORITHMS (all), SHARDS (8), PUSHR (pushr),
# ABLATION_ARGS (more `pushr ablation` options), SBATCH_ARGS (more sbatch options, e.g. --partition=...).
# The shards write OUT_DIR/shards/K, the merged study OUT_DIR itself; the job ids are printed, array first.
#
# Slurm runs this same file: as an array task it runs shard SLURM_ARRAY_TASK_ID + 1 of
# SLURM_ARRAY_TASK_COUNT, and with ABLATION_STAGE=merge it merges.
set -euo pipefail

pushr=${PUSHR:-pushr}
trials=${TRIALS:-100}
seed=${SEED:-1}
algorithms=${ALGORITHMS:-all}
read -r -a extra <<<"${ABLATION_ARGS:-}"

if [[ "${ABLATION_STAGE:-}" == "merge" ]]; then
    shards=()
    for folder in "$ABLATION_OUT"/shards/*; do
        [[ -d "$folder" ]] && shards+=("$folder")
    done
    exec "$pushr" ablation --merge "${shards[@]}" --out "$ABLATION_OUT"
fi

if [[ -n "${SLURM_ARRAY_TASK_ID:-}" ]]; then
    shard=$((SLURM_ARRAY_TASK_ID + 1))
    exec "$pushr" ablation "$ABLATION_SCENARIOS" --trials "$trials" --seed "$seed" --algorithms "$algorithms" \
        --shard "$shard/$SLURM_ARRAY_TASK_COUNT" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
        --out "$ABLATION_OUT/shards/$shard" "${extra[@]}"
fi

if [[ $# -lt 2 ]]; then
    sed -n '2,/^set -euo/p' "$0" | grep -v '^#SBATCH' | sed -n 's/^# \{0,1\}//p' >&2
    exit 2
fi
scenarios=$(realpath "$1")
out=$(realpath -m "$2")
shards=${3:-${SHARDS:-8}}
if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
    echo "ablation.sbatch: SHARDS must be a positive integer (got '$shards')" >&2
    exit 2
fi
[[ -d "$scenarios" ]] || { echo "ablation.sbatch: $1 is not a folder" >&2; exit 1; }
mkdir -p "$out/shards"
script=$(realpath "$0")
read -r -a sbatchArgs <<<"${SBATCH_ARGS:-}"
export ABLATION_SCENARIOS="$scenarios" ABLATION_OUT="$out" PUSHR="$pushr" TRIALS="$trials" SEED="$seed" \
    ALGORITHMS="$algorithms" ABLATION_ARGS="${ABLATION_ARGS:-}"
array=$(sbatch --parsable --export=ALL "${sbatchArgs[@]}" --array="0-$((shards - 1))" \
    --output="$out/shards/slurm-%a.out" "$script")
array=${array%%;*}
merge=$(ABLATION_STAGE=merge sbatch --parsable --export=ALL "${sbatchArgs[@]}" --dependency="afterok:$array" \
    --output="$out/merge.out" "$script")
echo "$array"
echo "${merge%%;*}"
