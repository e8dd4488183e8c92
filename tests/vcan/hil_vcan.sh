#!/usr/bin/env bash
# ctest vcan_hil: strider-plant and striderd over real vcan0..vcan2 inside the scripts/vcan-vm
# guest (tests/vcan/hil_guest.sh: a lockstep run, recorded and with frames injected, and a real-time HIL run of
# config/scenarios/vcan_short.yaml, can-utils recording and injecting), then the host-side
# checks of what the guest exported (test_vcan_traffic), against a lockstep run of the same
# scenario on the userspace virtual bus on the host. A VM that cannot run (no qemu, no
# kernel package, timeout) fails the test with vcan-vm's message; it never skips.
# Usage: hil_vcan.sh VCAN_VM BUILD_DIR SOURCE_DIR CHECKER_BINARY
set -uo pipefail
vm="$1" build="$2" src="$3" checker="$4"
export_dir="$build/vcan-vm/export/vcan_hil"
bins=()
for b in strider-scenario strider-plant striderd strider-candump; do
  [ -x "$build/bin/$b" ] || { echo "hil_vcan: $build/bin/$b missing (build it)"; exit 1; }
  bins+=(--copy "$build/bin/$b")
done
# 1.5 GB: MuJoCo, Cyclone DDS and the three processes, with every library in the RAM disk.
# Two vCPUs: TCG runs each on a host thread, and the plant and the daemon run side by side.
"$vm" --build-dir "$build" --name vcan_hil --memory 1536M --smp 2 --timeout 840 \
  --iface vcan0 --iface vcan1 --iface vcan2 --export "$export_dir" \
  --copy "$src/config" "${bins[@]}" \
  -- "$src/tests/vcan/hil_guest.sh" "$build/bin" "$src" "$src/config/scenarios/vcan_short.yaml"
rc=$?
if [ "$rc" -ne 0 ]; then
  echo "hil_vcan: FAIL: the VM run failed (scripts/vcan-vm exit $rc; console: $build/vcan-vm/work/vcan_hil/console.log)"
  exit 1
fi
# The reference: the same scenario in lockstep on the userspace virtual bus, on the host.
"$build/bin/strider-scenario" run "$src/config/scenarios/vcan_short.yaml" --out "$export_dir/host_virtual" \
  --mode hil --clock lockstep --no-plots || { echo "hil_vcan: FAIL: the virtual-bus reference run failed"; exit 1; }
STRIDER_VCAN_EXPORT="$export_dir" STRIDER_SOURCE_DIR="$src" "$checker" --gtest_color=no
