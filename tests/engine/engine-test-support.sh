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

# Every row of every table of DB, in an order and a form that do not depend on how the index was made: row ids
# (which the order of work decides) are left out, a take_id is replaced by its take's path, BLOBs are written in hex,
# and the columns that record the run itself (when, how long) are left out.
engine_index_rows() {
  local db=$1 table columns column type select
  for table in $(engine_sql "$db" "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name"); do
    columns=()
    while IFS='|' read -r column type; do
      case "$column" in
        id | rowid | *_at | seconds | *_seconds | *_s_taken | elapsed*) continue ;;
        take_id) columns+=("(SELECT path FROM takes WHERE takes.id = \"$table\".take_id) AS take_path") ;;
        *) if [ "${type^^}" = BLOB ]; then columns+=("hex(\"$column\")"); else columns+=("quote(\"$column\")"); fi ;;
      esac
    done < <(engine_sql "$db" "SELECT name, type FROM pragma_table_info('$table')")
    [ ${#columns[@]} -gt 0 ] || continue
    select=$(IFS=,; echo "${columns[*]}")
    echo "== $table"
    engine_sql "$db" "SELECT $select FROM \"$table\"" | LC_ALL=C sort
  done
}

# Fails, showing the first differences, unless the indexes A and B hold the same rows.
engine_same_rows() {
  local a=$1 b=$2
  if ! diff <(engine_index_rows "$a") <(engine_index_rows "$b") >"$a.diff"; then
    echo "engine test: $b does not hold the same rows as $a; first differences:" >&2
    head -n 20 "$a.diff" >&2
    return 1
  fi
}

engine_count() { engine_sql "$1" "SELECT count(*) FROM $2"; }
