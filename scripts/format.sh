#!/usr/bin/env bash
# Applies .clang-format to the tree's C++ (the shaders' GLSL and its shared C header are
# left as written); `format.sh --check` only reports, as the layout_clang_format test does.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=(-i)
[ "${1:-}" = "--check" ] && mode=(--dry-run -Werror)
git ls-files '*.cpp' '*.h' '*.c' | grep -v '^shaders/' | xargs clang-format "${mode[@]}"
