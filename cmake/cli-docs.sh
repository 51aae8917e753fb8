#!/bin/sh
# cli-docs.sh TOOL_EXE NAME VERSION OUT_DIR "TOOLS": writes NAME's man page (NAME.1, SEE ALSO naming the
# other TOOLS, a ';' or space separated list) and its bash, zsh and fish completions (NAME.bash, _NAME,
# NAME.fish) into OUT_DIR, generated from `TOOL_EXE --help` by cli-docs.awk.
# The build runs it after linking each tool (apps/CMakeLists.txt), so they never drift from the options.
set -eu
exe=$1 name=$2 version=$3 out=$4 tools=$(echo "$5" | tr ';' ' ')
here=$(dirname "$0")
mkdir -p "$out"
help=$(mktemp)
trap 'rm -f "$help"' EXIT
# A sanitized build runs its tools here too; a leak report at exit is not this step's business.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" "$exe" --help >"$help"
for kind in man bash zsh fish; do
  case $kind in
    man) file=$name.1 ;;
    bash) file=$name.bash ;;
    zsh) file=_$name ;;
    fish) file=$name.fish ;;
  esac
  awk -v tool="$name" -v output="$kind" -v version="$version" -v tools="$tools" -f "$here/cli-docs.awk" "$help" >"$out/$file.tmp"
  mv "$out/$file.tmp" "$out/$file"
done
