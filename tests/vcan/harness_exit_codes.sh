#!/usr/bin/env bash
# Checks that scripts/vcan-vm reports what happened and never hides a failure:
# the guest binary's exit status comes back unchanged, and a VM that cannot
# finish (timeout) or a missing binary gives the harness failure status 125.
# Usage: harness_exit_codes.sh SCRIPT BUILD_DIR
set -uo pipefail
vm="$1" build="$2"
failures=0
expect() {  # expect WANT_RC WANT_TEXT -- vcan-vm args...
  local want_rc="$1" want_text="$2"; shift 3
  local out rc
  out="$("$vm" --build-dir "$build" "$@" 2>&1)"; rc=$?
  if [ "$rc" -ne "$want_rc" ] || ! grep -q -- "$want_text" <<<"$out"; then
    echo "FAIL: vcan-vm $* exited $rc (want $want_rc), output without '$want_text':"
    echo "$out" | tail -n 20
    failures=$((failures + 1))
  else
    echo "ok: vcan-vm $* -> $rc"
  fi
}
# The guest's status (3, from a shell inside the VM that also sees its env).
expect 3 "guest saw vcan0 and X=a b" -- --name harness_rc --env "X=a b" -- /bin/sh -c \
  'test -e /sys/class/net/vcan0 && echo "guest saw vcan0 and X=$X"; exit 3'
# 1 s is far below the ~6 s an idle machine needs to boot: must be a timeout.
expect 125 "no exit marker within 1 s" -- --name harness_timeout --timeout 1 -- /bin/true
expect 125 "does not exist" -- --name harness_missing -- "$build/bin/no-such-binary"
[ "$failures" -eq 0 ] && echo "harness_exit_codes: PASSED" || echo "harness_exit_codes: $failures FAILED"
exit $((failures > 0))
