#!/usr/bin/env bash
# The archive index end to end (`keypose synth-archive`, `keypose index build`/`merge`), queried with the
# sqlite3 shell as anyone would. Usage: test_index_archive.sh CASE KEYPOSE WORKDIR (ctest runs each case).
# Exit 0 pass, 1 fail, 77 skipped (real data absent and not required).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/cli-case.sh"
# Every row of the archive, ids included (they are hashes of the paths, so they must agree too), in a fixed order.
rows() {
  sqlite3 "$1" <<'SQL'
SELECT * FROM takes ORDER BY path;
SELECT take_id, ordinal, time_s, frame, beat, bar, count, method, source, confidence, hex(descriptor), hex(mirrored)
  FROM keyposes ORDER BY take_id, ordinal;
SELECT * FROM errors ORDER BY path;
SELECT * FROM meta ORDER BY key;
SQL
}
count() { sqlite3 "$1" "SELECT count(*) FROM $2"; }
field() { sed -n "s/.*\"$2\": *\([^,}]*\).*/\1/p" <<<"$1"; }
# A small synthetic archive: short takes at a low rate keep each case to seconds.
synth() { "$keypose" synth-archive --takes "$1" --out "$2" --seconds 12 --fps 60 --seed 7 >/dev/null; }

case "$case_name" in
  second-run)
    synth 4 takes
    first=$("$keypose" index build takes --out a.sqlite --jobs 2)
    [ "$(field "$first" indexed)" = 4 ] || fail "first run: $first"
    before=$(rows a.sqlite)
    second=$("$keypose" index build takes --out a.sqlite --jobs 2)
    echo "$second"
    [ "$(field "$second" indexed)" = 0 ] && [ "$(field "$second" skipped)" = 4 ] &&
      [ "$(field "$second" failed)" = 0 ] || fail "second run did work: $second"
    [ "$before" = "$(rows a.sqlite)" ] || fail "the second run changed rows"
    # A changed take is indexed again, the others skipped.
    cp takes/dance-0003.trc takes/dance-0001.trc
    third=$("$keypose" index build takes --out a.sqlite)
    [ "$(field "$third" indexed)" = 1 ] && [ "$(field "$third" skipped)" = 3 ] || fail "after a change: $third"
    ;;
  killed-run)
    synth 16 takes  # enough that the poll below sees the run in its middle on a fast machine
    "$keypose" index build takes --out whole.sqlite --jobs 2 >/dev/null
    "$keypose" index build takes --out resumed.sqlite --jobs 1 >/dev/null &
    pid=$!
    for _ in $(seq 1 600); do
      n=$(sqlite3 resumed.sqlite "SELECT count(*) FROM takes" 2>/dev/null || echo 0)
      [ "${n:-0}" -ge 2 ] && break
      sleep 0.05
    done
    kill -9 "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    kept=$(count resumed.sqlite takes)
    echo "killed after $kept of 16 takes"
    [ "$kept" -ge 2 ] && [ "$kept" -lt 16 ] || fail "the run was not killed in the middle ($kept takes kept)"
    again=$("$keypose" index build takes --out resumed.sqlite --jobs 2)
    echo "$again"
    [ "$(field "$again" skipped)" = "$kept" ] || fail "the rerun did not skip the $kept takes kept: $again"
    [ "$(rows whole.sqlite)" = "$(rows resumed.sqlite)" ] || fail "killed and resumed rows differ from a whole run"
    ;;
  shards)
    synth 9 takes
    "$keypose" index build takes --out one.sqlite --shard 0/1 --jobs 2 >/dev/null
    "$keypose" index build takes --out s0.sqlite --shard 0/3 --jobs 1 >/dev/null
    # Shard 1 as a Slurm job array's task 2 of 3 (--array=1-3) would run it.
    SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 \
      "$keypose" index build takes --out s1.sqlite --jobs 2 >s1.json
    grep -q '"shard": *"1/3"' s1.json || fail "the Slurm variables did not pick shard 1/3: $(cat s1.json)"
    "$keypose" index build takes --out s2.sqlite --shard 2/3 --jobs 2 >/dev/null
    total=$(($(count s0.sqlite takes) + $(count s1.sqlite takes) + $(count s2.sqlite takes)))
    [ "$total" = 9 ] || fail "the shards hold $total takes, not 9"
    merged=$("$keypose" index merge s2.sqlite s0.sqlite s1.sqlite --out merged.sqlite)
    echo "$merged"
    [ "$(rows one.sqlite)" = "$(rows merged.sqlite)" ] || fail "3 shards merged differ from 1 shard"
    ;;
  broken-file)
    synth 3 takes
    printf 'PathFileType\t4\t(X/Y/Z)\tbroken.trc\nthis is not a TRC header\n1\t2\n' >takes/broken.trc
    out=$("$keypose" index build takes --out a.sqlite)
    echo "$out"
    [ "$(field "$out" indexed)" = 3 ] && [ "$(field "$out" failed)" = 1 ] || fail "$out"
    [ "$(count a.sqlite errors)" = 1 ] && [ "$(count a.sqlite takes)" = 3 ] || fail "rows: $(rows a.sqlite)"
    message=$(sqlite3 a.sqlite "SELECT code || ': ' || message FROM errors WHERE path = 'takes/broken.trc'")
    echo "$message"
    [[ "$message" == *"takes/broken.trc"* ]] || fail "the error does not name the file: $message"
    ;;
  manifest)
    synth 2 takes
    printf 'path,music,title,performer,year,room\ntakes/dance-0001.trc,takes/dance-0002.wav,"Bon odori, first",A. Dancer,2026,studio 2\n' >m.csv
    out=$("$keypose" index build m.csv --out a.sqlite)
    [ "$(field "$out" indexed)" = 1 ] || fail "$out"
    meta=$(sqlite3 a.sqlite "SELECT metadata, music FROM takes")
    echo "$meta"
    [ "$meta" = '{"performer":"A. Dancer","room":"studio 2","title":"Bon odori, first","year":"2026"}|takes/dance-0002.wav' ] ||
      fail "metadata or music not kept: $meta"
    ;;
  mapping)
    synth 2 takes
    "$keypose" index build takes --out a.sqlite >/dev/null
    sig=$(sqlite3 a.sqlite "SELECT json_extract(mapping, '$.signature') FROM takes LIMIT 1")
    before=$(sqlite3 a.sqlite "SELECT height_m FROM takes ORDER BY path")
    printf '{"format":"keypose-mapping","signature":"%s","parts":{},"scale":0.5}' "$sig" >fix.json
    printf '{"format":"keypose-mapping","signature":"1-00000000","parts":{},"scale":0.5}' >other-rig.json
    # A fix for another rig changes nothing but the options, so both takes are indexed again, as before.
    out=$("$keypose" index build takes --out a.sqlite --mapping other-rig.json)
    [ "$(field "$out" indexed)" = 2 ] || fail "new options did not index the takes again: $out"
    [ "$(sqlite3 a.sqlite "SELECT height_m FROM takes ORDER BY path")" = "$before" ] ||
      fail "a fix for another rig was applied"
    "$keypose" index build takes --out a.sqlite --mapping fix.json >/dev/null
    sqlite3 a.sqlite "SELECT height_m, json_extract(mapping, '$.scale_basis') FROM takes ORDER BY path"
    [ "$(sqlite3 a.sqlite "SELECT count(*) FROM takes WHERE json_extract(mapping, '$.scale_basis') = 'the scale given with the mapping'")" = 2 ] ||
      fail "the fix for the takes' rig was not applied"
    ;;
  joint-take)
    # A take as the app writes a video's poses: keypose-joints JSON with MediaPipe's joints as the mapper
    # knows them (web/src/video/landmarks-to-joints.js), here made from a synthetic take's markers.
    synth 1 takes
    node - takes/dance-0001.trc takes/dance-0001.json <<'JS'
const fs = require('fs');
const [trc, out] = process.argv.slice(2);
const lines = fs.readFileSync(trc, 'utf8').split('\n');
const names = lines[3].split('\t').slice(2).filter((n) => n);
const joints = { head_left: ['LFHD', 'LBHD'], head_right: ['RFHD', 'RBHD'] };
for (const [side, s] of [['left', 'L'], ['right', 'R']]) {
  Object.assign(joints, { [`${side}_shoulder`]: [`${s}SHO`], [`${side}_elbow`]: [`${s}ELB`],
    [`${side}_wrist`]: [`${s}WRA`, `${s}WRB`], [`${side}_hand`]: [`${s}FIN`], [`${side}_hip`]: [`${s}FWT`, `${s}BWT`],
    [`${side}_knee`]: [`${s}KNE`], [`${side}_ankle`]: [`${s}ANK`], [`${side}_heel`]: [`${s}HEE`], [`${side}_toe`]: [`${s}TOE`] });
}
const frames = [];
for (const line of lines.slice(5)) {
  const v = line.split('\t');
  if (v.length < 2 + 3 * names.length) continue;
  const xyz = v.slice(2, 2 + 3 * names.length).map(Number);
  const frame = [];
  for (const markers of Object.values(joints))
    for (let a = 0; a < 3; ++a)
      frame.push(Math.round(100 * markers.reduce((sum, m) => sum + xyz[3 * names.indexOf(m) + a], 0) / markers.length) / 100);
  frames.push(frame);
}
fs.writeFileSync(out, JSON.stringify({ format: 'keypose-joints', fps: 60, unit: 'mm', up: 'y', subject: 'video',
  names: Object.keys(joints), frames }));
JS
    rm takes/dance-0001.trc
    out=$("$keypose" index build takes --out a.sqlite)
    echo "$out"
    row=$(sqlite3 a.sqlite "SELECT format, beats_source, (SELECT count(*) FROM keyposes WHERE take_id = id) > 0 FROM takes")
    echo "$row"
    [ "$row" = "keypose-joints|music|1" ] || fail "the joint take was not indexed on its music with keyposes: $row"
    ;;
  real-data)
    data=${KEYPOSE_DATA:-$(cd "$(dirname "$0")/../.." && pwd)/../shared/data}
    if [ ! -d "$data" ]; then
      [ "${KEYPOSE_REQUIRE_DATA:-0}" = 1 ] && fail "test data absent: $data"
      echo "SKIP: test data absent ($data; set KEYPOSE_DATA)"
      exit 77
    fi
    data=$(cd "$data" && pwd -P)  # no '..' in it, which the hidden-file rule below would take for one
    # The whole folder (8 s of CPU here, December 2026: small enough for CI): every motion file of every
    # format is a take, the dataset tables beside them are passed over, the takes with music use it.
    out=$("$keypose" index build "$data" --out a.sqlite --jobs 2)
    echo "$out"
    sqlite3 a.sqlite "SELECT format, count(*), sum(beats_source = 'music'), sum(beats_source = 'none') FROM takes GROUP BY format;
                      SELECT * FROM errors"
    candidates=$(find -L "$data" -type f \( -iname '*.c3d' -o -iname '*.trc' -o -iname '*.bvh' -o -iname '*.amc' \
                 -o -iname '*.json' -o -iname '*.csv' \) ! -name 'config.json' ! -name '*.truth.json' \
                 ! -name '*.mapping.json' ! -path '*/.*' | wc -l)
    [ "$(field "$out" failed)" = 0 ] || fail "files failed: $out"
    [ $(($(field "$out" indexed) + $(field "$out" not_takes))) = "$candidates" ] ||
      fail "$candidates motion-file candidates, but: $out"
    [ "$(field "$out" not_takes)" -le 5 ] || fail "more than the 5 known dataset tables passed over: $out"
    for format in c3d trc bvh amc skeleton-json; do
      [ "$(sqlite3 a.sqlite "SELECT count(*) FROM takes WHERE format = '$format'")" -ge 1 ] || fail "no $format take"
    done
    # Every dance-with-melody take has its music (audio.mp3 beside it), and keyposes counted on it.
    songs=$(find -L "$data/dance-with-melody" -name skeletons.json | wc -l)
    [ "$(sqlite3 a.sqlite "SELECT count(*) FROM takes WHERE path LIKE '%dance-with-melody/%' AND beats_source = 'music'
                            AND (SELECT count(*) FROM keyposes WHERE take_id = id AND count >= 1) > 0")" = "$songs" ] ||
      fail "not every dance-with-melody take was indexed on its music"
    # A take without keyposes either has no beat in its motion, and says so, or has beats but no stop near
    # one (the walks: the energy method finds no keypose in a steady gait).
    [ "$(sqlite3 a.sqlite "SELECT count(*) FROM takes t WHERE (SELECT count(*) FROM keyposes WHERE take_id = t.id) = 0
                            AND NOT (beats_source = 'none' AND warnings LIKE '%no beat found in the motion%')
                            AND NOT beat_count > 0")" = 0 ] || fail "a take has no keypose and no reason"
    [ "$(sqlite3 a.sqlite "SELECT count(DISTINCT take_id) FROM keyposes")" -ge 50 ] ||
      fail "fewer than 50 takes have keyposes"
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "PASS $case_name"
