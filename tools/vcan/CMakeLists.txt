# strider-vcan-setup: static rtnetlink helper that creates vcan0 inside the
# qemu VM of scripts/vcan-vm (busybox `ip` cannot create vcan links). Static so
# the initramfs needs no loader or libraries for it.
add_executable(strider-vcan-setup vcan_setup.c)
set_target_properties(strider-vcan-setup PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(strider-vcan-setup PRIVATE strider_warnings)
target_link_options(strider-vcan-setup PRIVATE -static)
