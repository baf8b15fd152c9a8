# shellcheck shell=bash
# What the engine tests (tests/engine/*.sh) share: the CLI, a small synthetic archive with its single-process
# index (the reference every sharded run must equal), and the comparison of two indexes row by row. Source it.

engine_keypose=$(realpath "${KEYPOSE:-build/native/keypose}")
[ -x "$engine_keypose" ] || { echo "engine test: $engine_keypose is missing (bash scripts/build.sh)" >&2; exit 1; }

# The small archive: 6 distinct synthetic dances of 10 s at 120 fps, each with its music.
ENGINE_TAKES=${ENGINE_TAKES:-6}

# Prints the number of seconds since the epoch, with the fraction (for the closing line's timings).
engine_now() { date +%s.%N; }
engine_since() { awk -v start="$1" -v now="$(engine_now)" 'BEGIN { printf "%.1f", now - start }'; }

# Writes WORK/synth (the takes) and WORK/single.sqlite (one process, one job: the reference).
engine_reference_archive() {
  local work=$1
  "$engine_keypose" synth-archive --takes "$ENGINE_TAKES" --seconds 10 --fps 120 --seed 23 --out "$work/synth" \
    >"$work/synth-archive.json"
  # Outside any job array, whatever the caller's environment: this is the unsharded index.
  env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT \
    "$engine_keypose" index build "$work/synth" --out "$work/single.sqlite" --jobs 1 >"$work/single.json"
}

engine_sql() { sqlite3 -batch -noheader "$@"; }

# Fails, showing the first differences, unless the indexes A and B hold the same tables with the same rows, value
# for value (SQLite compares them itself: EXCEPT both ways, so no value goes through text; row ids included, since
# docs/archive-schema.md makes them a hash of the take's path, and the schema has no timestamps).
engine_same_rows() {
  local a=$1 b=$2 tables table differences=0 rows
  tables="SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name"
  if [ "$(engine_sql "$a" "$tables")" != "$(engine_sql "$b" "$tables")" ]; then
    echo "engine test: $a has the tables $(engine_sql "$a" "$tables" | paste -sd' '), $b has" \
      "$(engine_sql "$b" "$tables" | paste -sd' ')" >&2
    return 1
  fi
  for table in $(engine_sql "$a" "$tables"); do
    rows=$(engine_sql -quote "$a" "ATTACH '$b' AS other;
      SELECT 'only in $a', * FROM (SELECT * FROM main.\"$table\" EXCEPT SELECT * FROM other.\"$table\");
      SELECT 'only in $b', * FROM (SELECT * FROM other.\"$table\" EXCEPT SELECT * FROM main.\"$table\");")
    if [ -n "$rows" ] || [ "$(engine_count "$a" "$table")" != "$(engine_count "$b" "$table")" ]; then
      echo "engine test: table $table differs ($(engine_count "$a" "$table") rows in $a," \
        "$(engine_count "$b" "$table") in $b); first differing rows:" >&2
      printf '%s\n' "$rows" | head -n 6 | cut -c1-300 >&2
      differences=1
    fi
  done
  return $differences
}

engine_count() { engine_sql "$1" "SELECT count(*) FROM $2"; }

# Fails unless the shards SHARD... split the takes of the reference REF between them, each take in exactly one (a
# task that ignored its shard would index every take, and the merge alone could not tell).
engine_shards_split() {
  local ref=$1 shard total sum=0 counts=()
  shift
  total=$(engine_count "$ref" takes)
  for shard in "$@"; do
    counts+=("$(engine_count "$shard" takes)")
    sum=$((sum + counts[-1]))
  done
  if [ "$sum" -ne "$total" ]; then
    echo "engine test: the shards hold $(IFS=+; echo "${counts[*]}") = $sum takes, the archive $total" >&2
    return 1
  fi
  (IFS=+; echo "${counts[*]}")
}
