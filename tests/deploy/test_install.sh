#!/usr/bin/env bash
# The install layout and the Debian package, run from staging roots as they would run on the
# robot: cmake --install (DESTDIR) and cpack -G DEB + dpkg-deb -x each give a root in which
#   - the binaries, /etc/strider (relative paths of striderd.yaml resolved there), the
#     units and /etc/default/striderd are where the units expect them;
#   - striderd --help and striderd --check --json work, the report agrees with its exit status;
#   - the installed striderd and strider-plant run a short lockstep HIL session on the
#     installed configuration (virtual bus);
#   - a missing robot file is a clear error naming it.
# The package declares its dependencies and conffiles, and holds the same files as the install.
# usage: test_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
work=$(mktemp -d /tmp/strider_deploy.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; wait "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "test_install: FAIL: $*" >&2; exit 1; }
prefix=$(sed -n 's/^CMAKE_INSTALL_PREFIX:PATH=//p' "$build/CMakeCache.txt")
[ -n "$prefix" ] || fail "no CMAKE_INSTALL_PREFIX in $build/CMakeCache.txt"

check_root() {
  local root=$1 what=$2
  local bin=$root$prefix/bin cfg=$root/etc/strider/striderd.yaml units=$root/lib/systemd/system
  echo "== $what: $root"
  for b in striderd strider-plant strider-scenario strider-candump strider-canplayer strider-can-dbc; do
    [ -x "$bin/$b" ] || fail "$what: $prefix/bin/$b missing"
  done
  for f in striderd.yaml robot/strider.yaml robot/strider.urdf controller/default.yaml can/can_map.yaml \
           can/strider.dbc dds/loopback.xml; do
    [ -f "$root/etc/strider/$f" ] || fail "$what: /etc/strider/$f missing"
  done
  [ -f "$root/etc/default/striderd" ] || fail "$what: /etc/default/striderd missing"
  for u in striderd.service strider-plant.service strider-can@.service strider-vcan@.service; do
    [ -f "$units/$u" ] || fail "$what: unit $u missing"
  done
  # Every ExecStart binary of our own is in the root at the path the unit names.
  for exe in $(sed -n 's/^ExecStart=\([^ ]*\).*/\1/p' "$units/striderd.service" "$units/strider-plant.service"); do
    [ -x "$root$exe" ] || fail "$what: ExecStart $exe not in the install"
  done
  grep -q '^ExecStart=.*--config /etc/strider/striderd.yaml --start-damped' "$units/striderd.service" ||
    fail "$what: striderd.service does not start damped from /etc/strider/striderd.yaml"

  "$bin/striderd" --help > "$work/help.txt" || fail "$what: striderd --help exit $?"
  grep -q -- '--check' "$work/help.txt" || fail "$what: --help does not mention --check"

  # The robot's configuration: SocketCAN buses; a short latency measurement.
  local rc=0
  "$bin/striderd" --config "$cfg" --check --json --check-duration 0.5 > "$work/check.json" || rc=$?
  python3 "$src/tests/deploy/check_report.py" "$work/check.json" "$rc" socketcan:can 500 ||
    fail "$what: --check report"
  rc=0
  "$bin/striderd" --config "$cfg" --check > "$work/check.txt" || rc=$?
  grep -q '^result: ' "$work/check.txt" || fail "$what: --check text has no result line"
  # The stand-in plant's buses (virtual): the CAN items pass.
  rc=0
  "$bin/striderd" --config "$cfg" --check --json --check-duration 0 --bus virtual:strider > "$work/check_v.json" || rc=$?
  python3 "$src/tests/deploy/check_report.py" "$work/check_v.json" "$rc" virtual: || fail "$what: --check --bus virtual"

  # A short HIL session from the install: the installed plant and daemon in lockstep.
  local bus="virtual:deploy_$$_${what}?bitrate=0"
  "$bin/strider-plant" --robot "$root/etc/strider/robot/strider.yaml" --bus "$bus" --clock lockstep \
    > "$work/plant.log" 2>&1 &
  pids+=($!)
  rc=0
  timeout 120 "$bin/striderd" --config "$cfg" --bus "$bus" --clock lockstep --no-dds --duration 1 \
    > "$work/daemon.log" 2>&1 || rc=$?
  [ $rc -eq 0 ] || { cat "$work/daemon.log" "$work/plant.log" >&2; fail "$what: installed striderd exit $rc"; }
  grep -Eq 'stopped after [1-9][0-9]* servo cycles' "$work/daemon.log" ||
    { cat "$work/daemon.log" >&2; fail "$what: the installed daemon ran no servo cycle"; }
  kill "${pids[-1]}" 2>/dev/null || true
  wait "${pids[-1]}" 2>/dev/null || true

  # A missing file named by the configuration: not ready (exit 1), the error names it.
  rm -rf "$work/broken" && cp -r "$root/etc/strider" "$work/broken"
  rm "$work/broken/robot/strider.urdf"
  rc=0
  "$bin/striderd" --config "$work/broken/striderd.yaml" --check --check-duration 0 > /dev/null 2> "$work/err.txt" || rc=$?
  [ $rc -eq 1 ] || fail "$what: --check with a missing URDF: exit $rc, expected 1"
  grep -q 'strider.urdf (no such file)' "$work/err.txt" || { cat "$work/err.txt" >&2; fail "$what: the error does not name the URDF"; }
  echo "$what: ok ($(grep -o 'stopped after [0-9]* servo cycles' "$work/daemon.log"))"
}

# ---- cmake --install into a staging root ---------------------------------------------
DESTDIR="$work/stage" cmake --install "$build" > "$work/install.log" || { cat "$work/install.log" >&2; fail "cmake --install"; }
check_root "$work/stage" install

# ---- the Debian package from the same install rules ---------------------------------
(cd "$build" && cpack -G DEB -B "$work/cpack" > "$work/cpack.log" 2>&1) || { tail -20 "$work/cpack.log" >&2; fail "cpack"; }
deb=$(ls "$work"/cpack/strider_*.deb)
dpkg-deb -I "$deb" > "$work/deb_info.txt"
for dep in libc6 iproute2 systemd; do
  grep -Eq "^ Depends:.*\b$dep\b" "$work/deb_info.txt" || { cat "$work/deb_info.txt" >&2; fail "the package does not depend on $dep"; }
done
dpkg-deb -e "$deb" "$work/control"
grep -qx '/etc/strider/striderd.yaml' "$work/control/conffiles" || fail "striderd.yaml is not a conffile"
grep -qx '/etc/strider/controller/default.yaml' "$work/control/conffiles" || fail "the gains are not a conffile"
dpkg-deb -x "$deb" "$work/deb"
diff <(cd "$work/stage" && find . -type f | sort) <(cd "$work/deb" && find . -type f | sort) ||
  fail "the package and the install hold different files"
check_root "$work/deb" deb
echo "test_install: PASS ($(basename "$deb"), $(du -k "$deb" | cut -f1) KiB)"
