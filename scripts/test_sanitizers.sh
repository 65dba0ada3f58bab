#!/usr/bin/env bash
# The test suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer
# (leak checks on) in build-sanitize/. Any report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh tests
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DFACEDRIVE_BUILD_PYTHON=OFF \
  -DFACEDRIVE_BUILD_QT=OFF  # an ASan module cannot load into Debian's python; Qt's own leaks would drown facedrive-qt's test
cmake --build build-sanitize -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The Vulkan loader unloads the driver at vkDestroyInstance; memory lavapipe still holds
# from its own globals then looks leaked (frames in "<unknown module>"). Keeping the
# driver loaded for the whole process leaves LeakSanitizer able to see those roots;
# leaks of facedrive's own stay reported.
lavapipe=$(ls /usr/lib/*/libvulkan_lvp.so 2>/dev/null | head -1 || true)
if [ -n "$lavapipe" ]; then
  export LD_PRELOAD="$lavapipe" ASAN_OPTIONS="$ASAN_OPTIONS:verify_asan_link_order=0"
fi
# The consumer projects build without sanitizers against this build: skipped here.
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -E "_consumer$|^package_install$"
