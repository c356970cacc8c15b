#!/usr/bin/env bash
# nvd as an outside project sees it: `cmake --install` of this build into a fresh prefix, then
#   1. the layout (CLI, static stage libraries, headers, CMake package; no bench/CGAL parts,
#      no path into the source or build tree in the exported targets);
#   2. examples/embed configured with find_package(nvd) against that prefix only, built, and
#      run under the validation layer (its own instance/device lent to the engine);
#   3. every installed header compiled from the prefix (tests/install/all_headers);
#   4. the installed CLI and, when built, the installed Python module run.
#   bash install_test.sh BUILD_DIR SOURCE_DIR CXX_COMPILER [PYTHON]
set -uo pipefail
BUILD=$1
SRC=$2
CXX=$3
PYTHON=${4:-}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
PREFIX=$WORK/prefix
export NVD_VALIDATION=1 LP_NUM_THREADS=2
passed=0
failed=0
ok() { echo "ok: $1"; passed=$((passed + 1)); }
bad() { echo "FAILED: $1"; failed=$((failed + 1)); }
finish() {
  echo "install test: $passed passed, $failed failed"
  [[ $failed -eq 0 ]]
  exit $?
}

# Outside projects are configured like nvd itself: same compiler, ccache when there is one,
# and no user or system package registry (so only PREFIX can provide nvd).
configure_args=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_PREFIX_PATH="$PREFIX"
                -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
if command -v ccache > /dev/null; then configure_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

# --- 0. install
if ! cmake --install "$BUILD" --prefix "$PREFIX" > "$WORK/install.log" 2>&1; then
  bad "cmake --install: $(tail -3 "$WORK/install.log")"
  finish
fi
ok "cmake --install into a fresh prefix"

# --- 1. layout
missing=""
for f in bin/nvd lib/cmake/nvd/nvdConfig.cmake lib/cmake/nvd/nvdConfigVersion.cmake lib/cmake/nvd/nvdTargets.cmake \
  lib/libnvd_core.a lib/libnvd_shaders.a lib/libnvd_engine.a lib/libnvd_grid.a lib/libnvd_fit.a \
  include/nvd/core/grid.h include/nvd/engine/context.h include/nvd/engine/ops/conv3d_op.h include/nvd/io/canonical.h \
  include/nvd/grid/udf.h include/nvd/grid/boundary.h include/nvd/grid/cells.h include/nvd/net/inference.h \
  include/nvd/fit/reconstruct.h include/nvd/fit/output/write_reconstruction.h; do
  [[ -e "$PREFIX/$f" ]] || missing="$missing $f"
done
if [[ -n "$missing" ]]; then bad "layout: missing$missing"; else ok "layout: CLI, libraries, headers, CMake package"; fi
# (fit/cells/ransac_surfaces.h is nvd's own RANSAC; the CGAL baseline is bench/ransac, nvd-ransac.)
leaked=$(find "$PREFIX" -name 'nvd-ransac*' -o -name 'nvd-bench*' -o -path '*/bench*' -o -path '*include/nvd/cli*')
if [[ -n "$leaked" ]]; then
  bad "bench/CGAL/cli parts were installed: $leaked"
else
  ok "no bench, CGAL baseline or cli headers installed"
fi
if grep -qi cgal "$PREFIX"/lib/cmake/nvd/*.cmake; then bad "the exported targets mention CGAL"; else ok "no CGAL in the package"; fi
if grep -lF -e "$SRC" -e "$BUILD" "$PREFIX"/lib/cmake/nvd/*.cmake > "$WORK/leaks.txt"; then
  bad "exported targets point into the source/build tree: $(grep -hF -e "$SRC" -e "$BUILD" "$PREFIX"/lib/cmake/nvd/*.cmake | head -2)"
else
  ok "exported targets are relative to the prefix"
fi

# --- 2. the embedding example against the prefix
if cmake -S "$SRC/examples/embed" -B "$WORK/embed" "${configure_args[@]}" > "$WORK/embed-configure.log" 2>&1 &&
  cmake --build "$WORK/embed" -j 2 > "$WORK/embed-build.log" 2>&1; then
  ok "examples/embed configured and built with find_package(nvd)"
  nvd_dir=$(sed -n 's/^nvd_DIR:PATH=//p' "$WORK/embed/CMakeCache.txt")
  if [[ "$nvd_dir" == "$PREFIX/lib/cmake/nvd" ]]; then ok "nvd found in the prefix ($nvd_dir)"; else bad "nvd found in '$nvd_dir', not the prefix"; fi
  if "$WORK/embed/nvd-embed-example" 48 > "$WORK/embed.stdout" 2> "$WORK/embed.stderr"; then
    cat "$WORK/embed.stdout"
    grid=$(sed -n 's/^grid: //p' "$WORK/embed.stdout")
    voxels=$(sed -n 's/^boundary voxels: //p' "$WORK/embed.stdout")
    cells=$(sed -n 's/^cells: //p' "$WORK/embed.stdout")
    # The plate with a pocket has 11 planar faces (the top is one ring around the pocket); at
    # 48^3 the pocket walls are under 4 voxels high and may lose their cells, the plate's six
    # faces and the pocket floor may not.
    if [[ "$grid" == "48^3" && "$voxels" =~ ^[0-9]+$ && $voxels -gt 1000 && "$cells" =~ ^[0-9]+$ && $cells -ge 8 ]]; then
      ok "embed: grid $grid, $voxels boundary voxels, $cells cells"
    else
      bad "embed output: grid '$grid', boundary voxels '$voxels', cells '$cells'"
    fi
    if grep -q "^validation: on, 0 errors$" "$WORK/embed.stdout" && ! grep -qi "validation error" "$WORK/embed.stderr"; then
      ok "embed: validation on, no validation error"
    else
      bad "embed validation: $(tail -1 "$WORK/embed.stdout"); $(grep -i -m2 "validation" "$WORK/embed.stderr")"
    fi
  else
    bad "embed run failed: $(tail -3 "$WORK/embed.stderr")"
  fi
  if "$WORK/embed/nvd-embed-example" 9 > /dev/null 2> "$WORK/embed-bad.stderr"; then
    bad "embed accepted resolution 9"
  elif [[ $(grep -c . "$WORK/embed-bad.stderr") -eq 1 ]] && grep -q "resolution '9'" "$WORK/embed-bad.stderr"; then
    ok "embed: bad resolution is one error line ($(cat "$WORK/embed-bad.stderr"))"
  else
    bad "embed bad resolution: $(cat "$WORK/embed-bad.stderr")"
  fi
else
  bad "examples/embed: $(grep -h -m5 -iE "error|undefined" "$WORK/embed-configure.log" "$WORK/embed-build.log" 2> /dev/null)"
fi

# --- 3. every installed header from the prefix
if cmake -S "$SRC/tests/install/all_headers" -B "$WORK/headers" "${configure_args[@]}" > "$WORK/headers-configure.log" 2>&1 &&
  cmake --build "$WORK/headers" > "$WORK/headers-build.log" 2>&1; then
  ok "installed headers compile from the prefix ($(sed -n 's/^-- all_headers: \([0-9]*\) headers.*/\1/p' "$WORK/headers-configure.log") headers)"
else
  bad "installed headers: $(grep -m3 -E "error|Error" "$WORK/headers-configure.log" "$WORK/headers-build.log")"
fi

# --- 4. the installed CLI and Python module
if "$PREFIX/bin/nvd" devices > "$WORK/devices.txt" 2>&1 && grep -q . "$WORK/devices.txt"; then
  ok "installed nvd runs (nvd devices)"
else
  bad "installed nvd devices: $(cat "$WORK/devices.txt")"
fi
if [[ -n "$PYTHON" ]]; then
  if version=$(PYTHONPATH="$PREFIX/lib/python3/dist-packages" "$PYTHON" -c \
    "import nvd, os; assert nvd.__file__.startswith(os.environ['PYTHONPATH']), nvd.__file__; print(nvd.__version__)" 2>&1); then
    ok "installed Python module imports from lib/python3/dist-packages (version $version)"
  else
    bad "installed Python module: $version"
  fi
fi
finish
