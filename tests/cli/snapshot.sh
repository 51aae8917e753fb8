# Snapshots of a folder for the bad-input tests: that a tool created or changed no file outside its
# intended outputs. Source after lib.sh.

# snapshot DIR: every path below DIR, sorted, folders ending in '/', files with their SHA-256.
snapshot() {
  (cd "$1" && {
    find . -mindepth 1 -type d -printf '%p/\n'
    find . -mindepth 1 ! -type d -exec sha256sum {} + | sed -E 's/^\\?([0-9a-f]{64}) [ *](.*)$/\2 \1/'
  } | LC_ALL=C sort)
}

# expect_unchanged DIR BEFORE [OUTPUT...]: DIR holds exactly what BEFORE recorded, except the named outputs
# (paths relative to DIR, and anything below them), which may have appeared or changed.
expect_unchanged() {
  local dir=$1 before=$2
  shift 2
  local now filter=cat
  now=$(snapshot "$dir")
  if [ $# -gt 0 ]; then
    local pattern="" o
    for o in "$@"; do pattern="$pattern|^\./$(printf '%s' "$o" | sed 's/[.[\*^$()+?{|]/\\&/g')([/ ]|$)"; done
    filter="grep -vE ${pattern#|}"
  fi
  local d
  d=$(diff <(printf '%s\n' "$before" | $filter) <(printf '%s\n' "$now" | $filter))
  if [ -z "$d" ]; then ok; else fail "files outside the intended outputs were created or changed: $d"; fi
}

