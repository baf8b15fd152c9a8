#!/usr/bin/env bash
# `keypose index search` end to end on a small synthetic archive (`synth-archive`, `index build`), its answers
# checked against the archive's own rows with the sqlite3 shell. Usage: test_index_search.sh CASE KEYPOSE WORKDIR
# (ctest runs each case). Exit 0 pass, 1 fail.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/cli-case.sh"
# The values of a key in the order they appear in the pretty-printed JSON.
values() { sed -n "s/^ *\"$2\": *\"\{0,1\}\([^\",]*\)\"\{0,1\},\{0,1\}$/\1/p" <<<"$1"; }
archive() {
  "$keypose" synth-archive --takes 3 --out takes --seconds 12 --fps 60 --seed 7 >/dev/null
  "$keypose" index build takes --out a.sqlite --jobs 2 >/dev/null
}
# A keypose of the archive: its take and time (the ordinal-th of take 2's).
keypose_time() { sqlite3 a.sqlite "SELECT k.time_s FROM keyposes k JOIN takes t ON t.id = k.take_id WHERE t.path = 'takes/dance-0002.trc' ORDER BY ordinal LIMIT 1 OFFSET $1"; }

case "$case_name" in
  own-keypose)
    archive
    t=$(keypose_time 2)
    out=$("$keypose" index search a.sqlite --take takes/dance-0002.trc --time "$t" -k 5)
    echo "$out" | head -40
    [ "$(values "$out" distance | head -1)" = "0.0" ] || fail "the query's own keypose is not the first at distance 0"
    [ "$(values "$out" take | sed -n 2p)" = "takes/dance-0002.trc" ] || fail "first result is not the query's take"
    [ "$(values "$out" distance | wc -l)" = 5 ] || fail "-k 5 did not give 5 results"
    sort -g -c <(values "$out" distance) || fail "distances are not increasing"
    ;;
  exclude-take)
    archive
    t=$(keypose_time 1)
    out=$("$keypose" index search a.sqlite --take takes/dance-0002.trc --time "$t" -k 50 --exclude-take --mirror)
    n=$(sqlite3 a.sqlite "SELECT count(*) FROM keyposes k JOIN takes t ON t.id = k.take_id WHERE t.path != 'takes/dance-0002.trc'")
    [ "$(values "$out" take | tail -n +2 | grep -c dance-0002 || true)" = 0 ] || fail "--exclude-take kept the query's take"
    [ "$(values "$out" distance | wc -l)" = "$n" ] || fail "expected all $n keyposes of the other takes"
    ;;
  take-not-indexed)
    # A take outside the archive is read and described at the time; the same file indexed gives the same pose.
    archive
    mkdir other && cp takes/dance-0002.trc other/copy.trc
    t=$(keypose_time 3)
    out=$("$keypose" index search a.sqlite --take other/copy.trc --time "$t" -k 1)
    echo "$out"
    grep -q '"in_archive": false' <<<"$out" || fail "the query was not read from the file"
    [ "$(values "$out" take | tail -1)" = "takes/dance-0002.trc" ] || fail "the copy's pose did not find its original"
    d=$(values "$out" distance)
    awk -v d="$d" 'BEGIN { exit !(d < 0.001) }' || fail "the copy's pose is $d body heights from its original"
    ;;
  pose-file)
    # A one-frame TRC (the header's frame count set to 1, the first frame kept) is a pose to search by.
    archive
    { head -5 takes/dance-0001.trc | sed '3s/\t721\t/\t1\t/;3s/\t721$/\t1/'; sed -n '6,7p' takes/dance-0001.trc | grep -v '^\s*$' | head -1; } >pose.trc
    out=$("$keypose" index search a.sqlite --pose pose.trc -k 3 --body lower)
    echo "$out"
    [ "$(values "$out" distance | wc -l)" = 3 ] || fail "no 3 results for a pose file"
    grep -q '"body": "lower"' <<<"$out" || fail "--body lower not applied"
    ;;
  errors)
    archive
    echo "not a database" >notes.txt
    set +e
    out=$("$keypose" index search notes.txt --pose takes/dance-0001.trc); code=$?
    [ $code = 2 ] && grep -q 'notes.txt: not an SQLite database' <<<"$out" || fail "not an archive ($code): $out"
    sqlite3 newer.sqlite "PRAGMA user_version = 2; CREATE TABLE later (x)"
    out=$("$keypose" index search newer.sqlite --pose takes/dance-0001.trc); code=$?
    [ $code = 2 ] && grep -q 'schema version 2 is newer than this keypose knows (1)' <<<"$out" ||
      fail "newer schema ($code): $out"
    out=$("$keypose" index search a.sqlite --take takes/gone.trc --time 1); code=$?
    [ $code = 2 ] && grep -q 'takes/gone.trc is not in a.sqlite and cannot be read' <<<"$out" ||
      fail "missing take ($code): $out"
    out=$("$keypose" index search a.sqlite --take takes/dance-0001.trc 2>/dev/null); code=$?
    [ $code = 2 ] && grep -q -- '--take needs --time' <<<"$out" || fail "--take without --time ($code): $out"
    out=$("$keypose" index search a.sqlite --pose pose.trc --take takes/dance-0001.trc --time 1 2>/dev/null); code=$?
    [ $code = 2 ] || fail "--pose with --take accepted ($code): $out"
    ;;
  *) fail "unknown case $case_name" ;;
esac
echo "ok: $case_name"
