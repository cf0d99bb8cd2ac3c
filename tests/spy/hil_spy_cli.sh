#!/usr/bin/env bash
# hil-spy's command line without a display: --help, exit status 2 for a bad
# command line, and the installed copy finding its jar relative to itself
# (also through a symlink), or saying which jar is missing.
# Usage: hil_spy_cli.sh BUILD_TREE_HIL_SPY INSTALL_COPY TYPES_JAR
set -uo pipefail
spy=$1 installed=$2 types_jar=$3
failures=0
check() {  # check DESCRIPTION EXPECTED_STATUS EXPECTED_OUTPUT_REGEX COMMAND...
  local what=$1 want=$2 pattern=$3 output status
  shift 3
  output=$("$@" 2>&1)
  status=$?
  if [ "$status" -ne "$want" ] || ! grep -qE -- "$pattern" <<<"$output"; then
    echo "FAIL: $what: exit $status (want $want), output:"
    echo "$output"
    failures=$((failures + 1))
  else
    echo "ok: $what (exit $status)"
  fi
}

check "--help" 0 'EXIT STATUS' "$spy" --help
check "-h names the default URL" 0 'udpm://239\.255\.76\.67:7667\?ttl=0' "$spy" -h
check "unknown option" 2 "unknown argument '--bogus'" "$spy" --bogus
check "--lcm-url without a URL" 2 'needs a URL' "$spy" --lcm-url
check "--lcm-url= empty" 2 'needs a URL' "$spy" --lcm-url=
check "no display" 1 'no X display' env -u DISPLAY "$spy" --lcm-url='udpm://239.255.76.67:7667?ttl=0'

prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
mkdir -p "$prefix/bin" "$prefix/share/java" "$prefix/elsewhere"
cp "$installed" "$prefix/bin/hil-spy"
check "installed, jar missing" 1 "$prefix/bin/../share/java/hil_lcmtypes.jar is missing" \
  env -u DISPLAY "$prefix/bin/hil-spy"
cp "$types_jar" "$prefix/share/java/hil_lcmtypes.jar"
check "installed, jar found" 1 'no X display' env -u DISPLAY "$prefix/bin/hil-spy"
ln -s "$prefix/bin/hil-spy" "$prefix/elsewhere/hil-spy"
check "installed, through a symlink" 1 'no X display' env -u DISPLAY "$prefix/elsewhere/hil-spy"
check "installed --help lists its jar" 0 "$prefix/bin/../share/java/hil_lcmtypes.jar" \
  "$prefix/elsewhere/hil-spy" --help
exit $((failures > 0))
