# Cross-compiling for Debian armhf (the Lambda module's IGEPv2 board: ARM Cortex-A8, 32-bit) with
# Debian's multiarch cross toolchain: crossbuild-essential-armhf and the :armhf -dev packages,
# which live beside the host's in /usr/lib/arm-linux-gnueabihf. scripts/cross-armhf.sh installs
# them and uses this file. Programs built here run on this machine through qemu-arm.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR armv7l)
set(RADAR_CROSS_TRIPLET arm-linux-gnueabihf)
set(CMAKE_C_COMPILER ${RADAR_CROSS_TRIPLET}-gcc)
set(CMAKE_CXX_COMPILER ${RADAR_CROSS_TRIPLET}-g++)
set(CMAKE_STRIP ${RADAR_CROSS_TRIPLET}-strip CACHE FILEPATH "strip for the target")
set(CMAKE_LIBRARY_ARCHITECTURE ${RADAR_CROSS_TRIPLET})

# Libraries and headers: only the target's (multiarch: /usr with the armhf lib folder);
# programs (pkg-config, help2man, gzip) are the host's.
set(CMAKE_FIND_ROOT_PATH /usr/${RADAR_CROSS_TRIPLET} /usr)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_IGNORE_PATH /usr/lib/x86_64-linux-gnu /lib/x86_64-linux-gnu /usr/include/x86_64-linux-gnu)
# pkg-config must see only the armhf .pc files (fftw3f).
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${RADAR_CROSS_TRIPLET}/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")

# Test discovery, man pages and ctest run the armhf programs through the emulator. No -L: the
# armhf libc is the multiarch libc6:armhf in /lib; with -L /usr/arm-linux-gnueabihf (the cross
# toolchain's copy) every program that starts a thread crashes in qemu-arm 7.2.
find_program(RADAR_QEMU_ARM qemu-arm)
if(RADAR_QEMU_ARM)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${RADAR_QEMU_ARM})
endif()

# The Debian package's architecture (cmake/RadarPackaging.cmake).
set(RADAR_DEBIAN_ARCH armhf)
