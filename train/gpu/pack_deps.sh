#!/usr/bin/env bash
# train/gpu/pack_deps.sh ARCHIVE: the headers of Eigen and CLI11 and zlib's headers and static
# library from this machine as one .tar.xz, for a CUDA machine that lacks them
# (train/gpu/build.sh unpacks it). Used by train/gpu/pack_data.sh and bench/gpu/prepare.sh;
# an existing archive is kept.
set -euo pipefail
[[ $# -eq 1 ]] || { echo "usage: train/gpu/pack_deps.sh ARCHIVE" >&2; exit 2; }
archive=$1
[[ -f $archive ]] && exit 0
for f in /usr/include/eigen3/Eigen /usr/include/CLI /usr/include/zlib.h /usr/lib/x86_64-linux-gnu/libz.a; do
  [[ -e $f ]] || { echo "train/gpu/pack_deps.sh: $f not found (install libeigen3-dev, libcli11-dev, zlib1g-dev)" >&2; exit 1; }
done
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
mkdir -p "$stage/eigen3" "$stage/CLI11" "$stage/zlib" "$(dirname "$archive")"
cp -r /usr/include/eigen3/Eigen "$stage/eigen3/"
cp -r /usr/include/CLI "$stage/CLI11/"
cp /usr/include/zlib.h /usr/include/zconf.h /usr/lib/x86_64-linux-gnu/libz.a "$stage/zlib/"
tar -cJf "$archive.tmp" -C "$stage" eigen3 CLI11 zlib
mv "$archive.tmp" "$archive"
