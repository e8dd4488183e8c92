#!/usr/bin/env bash
# systemd-analyze verify on every strider unit, against the staged install: a root holding
# the cmake --install tree, the host's own units (targets the units order against) and the
# host's ip / modprobe at the paths the units name. Each verify must exit 0 and print nothing;
# a deliberately broken copy of striderd.service must be reported (verify really ran).
# usage: test_systemd_units.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
command -v systemd-analyze > /dev/null || { echo "test_systemd_units: FAIL: no systemd-analyze (scripts/install-deps)" >&2; exit 1; }
root=$(mktemp -d /tmp/strider_units.XXXXXX)
trap 'rm -rf "$root"' EXIT
fail() { echo "test_systemd_units: FAIL: $*" >&2; exit 1; }
DESTDIR="$root" cmake --install "$build" > /dev/null
units=$root/lib/systemd/system
[ -d "$units" ] || fail "no units installed in $units"
cp -rn /lib/systemd/system/. "$units/"
mkdir -p "$root/sbin"
cp "$(readlink -f /sbin/ip)" "$root/sbin/ip"
cp "$(readlink -f /sbin/modprobe)" "$root/sbin/modprobe"
cd "$root"
n=0
for u in striderd.service strider-plant.service strider-can@can0.service strider-can@can1.service \
         strider-can@can2.service strider-vcan@vcan0.service; do
  rc=0
  out=$(systemd-analyze verify --root="$root" "$u" 2>&1) || rc=$?
  [ $rc -eq 0 ] && [ -z "$out" ] || fail "$u: systemd-analyze verify exit $rc: $out"
  echo "$u: verified"
  n=$((n + 1))
done
sed 's/^LimitRTPRIO=95$/LimitRTPRIO=95x/' "$units/striderd.service" > "$units/strider-broken.service"
out=$(systemd-analyze verify --root="$root" strider-broken.service 2>&1) || true
echo "$out" | grep -q 'Failed to parse resource value' || fail "a broken unit was not reported: $out"
echo "test_systemd_units: PASS ($n units; a broken LimitRTPRIO is reported)"
