# Finds volk as Debian's libvulkan-volk-dev ships it: volk.h and volk.c, to compile in.
# Sets VOLK_INCLUDE_DIR, VOLK_SOURCE and Volk_FOUND.
find_path(VOLK_INCLUDE_DIR volk.h)
find_file(VOLK_SOURCE volk.c HINTS ${VOLK_INCLUDE_DIR})
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Volk REQUIRED_VARS VOLK_INCLUDE_DIR VOLK_SOURCE)
mark_as_advanced(VOLK_INCLUDE_DIR VOLK_SOURCE)
