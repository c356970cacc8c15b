#!/usr/bin/env bash
# `nvd dataset` as a user runs it: two seeds at a small resolution (files, headers, one
# progress line per part and a summary), a resumed run that skips finished files and rebuilds
# a missing or damaged one identically, test seeds and split-crossing ranges refused, and bad
# arguments giving one `nvd: error:` line and a non-zero exit.
#   bash dataset_test.sh NVD_EXECUTABLE SOURCE_DIR
source "$(dirname "$0")/../cli/harness.sh" "$@"
OUT=$WORK/ds
SMALL=(--resolution 64 --patches-per-part 3 --points 3000)

# check_file PATH SEED: the .nvdp header (train/patch_file.h) says R=64, 3 patches of 32^3, SEED.
check_file() {
  python3 - "$1" "$2" <<'PY'
import struct, sys
b = open(sys.argv[1], "rb").read()
assert b[:8] == b"NVDPATCH", "magic"
version, edge, count, r = struct.unpack_from("<4I", b, 8)
seed, = struct.unpack_from("<Q", b, 24)
noise, band = struct.unpack_from("<2f", b, 32)
assert (version, edge, count, r, seed) == (1, 32, 3, 64, int(sys.argv[2])), (version, edge, count, r, seed)
assert 0.0 <= noise <= 0.015 and abs(band - 0.07) < 1e-6, (noise, band)
patch = 12 + 4 * 32**3 * 2 + 2 * 32**3 // 8
assert len(b) == 64 + count * patch, len(b)
PY
}

# 1. Two seeds.
"$NVD" dataset -o "$OUT" --split train --first 5 --count 2 "${SMALL[@]}" > "$WORK/run1.stdout" 2> "$WORK/run1.stderr"
rc=$?
if [[ $rc -eq 0 ]]; then ok "two seeds: exit 0"; else bad "two seeds: exit $rc: $(tail -3 "$WORK/run1.stderr")"; fi
check_file "$OUT/train/5.nvdp" 5 && check_file "$OUT/train/6.nvdp" 6 && ok "two seeds: train/5.nvdp and train/6.nvdp" ||
  bad "two seeds: files"
if [[ $(grep -cE '^seed [56] \([a-z]+\): 3 patches, noise [0-9.]+; generate .* s, gt .* points .* features .* labels .* analytic .* write [0-9.]+ s$' "$WORK/run1.stdout") -eq 2 ]] &&
  grep -qE '^nvd dataset: 2 parts written \(6 patches\), 0 already there, 0 failed' "$WORK/run1.stdout"; then
  ok "two seeds: one progress line per part and the summary"
else
  bad "two seeds: output: $(cat "$WORK/run1.stdout")"
fi
ls "$OUT/train" | grep -q tmp && bad "a .tmp file was left behind" || ok "no .tmp left behind"
md5_5=$(md5sum < "$OUT/train/5.nvdp")
md5_6=$(md5sum < "$OUT/train/6.nvdp")

# 2. Resume: both are there and skipped, untouched.
"$NVD" dataset -o "$OUT" --split train --first 5 --count 2 "${SMALL[@]}" > "$WORK/run2.stdout" 2> "$WORK/run2.stderr"
if [[ $? -eq 0 && $(grep -c 'exists, skipped' "$WORK/run2.stdout") -eq 2 ]] &&
  grep -qE '^nvd dataset: 0 parts written \(0 patches\), 2 already there, 0 failed' "$WORK/run2.stdout" &&
  [[ $(md5sum < "$OUT/train/5.nvdp") == "$md5_5" ]]; then
  ok "resume: finished files skipped"
else
  bad "resume: $(cat "$WORK/run2.stdout" "$WORK/run2.stderr")"
fi

# 3. A missing and a damaged file are rebuilt, byte-identical (deterministic per seed), with
# two worker threads.
rm "$OUT/train/6.nvdp"
head -c 1000 "$OUT/train/5.nvdp" > "$WORK/cut" && mv "$WORK/cut" "$OUT/train/5.nvdp"
"$NVD" dataset -o "$OUT" --split train --first 5 --count 2 "${SMALL[@]}" --jobs 2 > "$WORK/run3.stdout" 2> "$WORK/run3.stderr"
if [[ $? -eq 0 ]] && grep -q '^seed 5: rebuilding, the existing file is unreadable' "$WORK/run3.stdout" &&
  grep -qE '^nvd dataset: 2 parts written' "$WORK/run3.stdout" &&
  [[ $(md5sum < "$OUT/train/5.nvdp") == "$md5_5" && $(md5sum < "$OUT/train/6.nvdp") == "$md5_6" ]]; then
  ok "resume: a missing and a truncated file rebuilt identically (--jobs 2)"
else
  bad "resume rebuild: $(cat "$WORK/run3.stdout" "$WORK/run3.stderr")"
fi

# 4. --noise fixes every part's sigma (evaluation sets at one noise level).
"$NVD" dataset -o "$WORK/fixed" --split val --first 100000 --count 2 "${SMALL[@]}" --noise 0.01 > "$WORK/run4.stdout" 2> "$WORK/run4.stderr"
if [[ $? -eq 0 && $(grep -cE '^seed 10000[01] \([a-z]+\): 3 patches, noise 0\.0100;' "$WORK/run4.stdout") -eq 2 ]]; then
  ok "--noise 0.01: both parts at sigma 0.0100"
else
  bad "--noise: $(cat "$WORK/run4.stdout" "$WORK/run4.stderr")"
fi

# expect_error NAME PATTERN ARGS...: exit 1 and exactly one stderr line "nvd: error: ..." matching PATTERN.
expect_error() {
  local name=$1 pattern=$2
  shift 2
  "$NVD" dataset "$@" > "$WORK/$name.stdout" 2> "$WORK/$name.stderr"
  local rc=$?
  if [[ $rc -ne 1 ]]; then bad "$name: exit code $rc, expected 1 ($(head -c 300 "$WORK/$name.stderr"))"; return; fi
  if [[ $(grep -c . "$WORK/$name.stderr") -ne 1 ]] || ! grep -qE "^nvd: error: .*($pattern)" "$WORK/$name.stderr"; then
    bad "$name: expected one error line matching '$pattern', got: $(cat "$WORK/$name.stderr")"
    return
  fi
  ok "$name ($(cat "$WORK/$name.stderr"))"
}

# 4. Test seeds and ranges across splits.
expect_error test_split "test seeds \(110000 and up\) are never used" -o "$WORK/t" --split test --first 110000 --count 1
expect_error test_seeds "are not all in split 'val'" -o "$WORK/t" --split val --first 109999 --count 2
expect_error train_test_seeds "are not all in split 'train'" -o "$WORK/t" --split train --first 110000 --count 1
expect_error crossing "seeds 99999..100000 are not all in split 'train'" -o "$WORK/t" --split train --first 99999 --count 2
[[ -e "$WORK/t/test" ]] && bad "a refused run created DIR/test" || ok "refused runs wrote no test folder"

# 5. Bad arguments.
expect_error bad_split "--split 'foo': expected train, val or test" -o "$WORK/t" --split foo --first 0 --count 1
expect_error zero_count "--count must be at least 1" -o "$WORK/t" --split train --first 0 --count 0
expect_error low_resolution "--resolution 16 is outside 32..1024" -o "$WORK/t" --split train --first 0 --count 1 --resolution 16
expect_error zero_patches "--patches-per-part must be at least 1" -o "$WORK/t" --split train --first 0 --count 1 --patches-per-part 0
expect_error clean_share "--clean-share must be in \[0, 1\]" -o "$WORK/t" --split train --first 0 --count 1 --clean-share 2
expect_error max_noise "--max-noise must be in \[0, 0.1\]" -o "$WORK/t" --split train --first 0 --count 1 --max-noise -0.5
expect_error zero_jobs "--jobs must be at least 1" -o "$WORK/t" --split train --first 0 --count 1 --jobs 0
expect_error other_resolution "5.nvdp holds seed 5 at R=64, not seed 5 at R=128; use another output folder" \
  -o "$OUT" --split train --first 5 --count 1 --resolution 128
"$NVD" dataset --split train --first 0 --count 1 > /dev/null 2> "$WORK/no_output.stderr"
rc=$?
if [[ $rc -ge 100 ]] && grep -q -- "--output is required" "$WORK/no_output.stderr"; then
  ok "missing -o: usage error $rc"
else
  bad "missing -o: exit $rc: $(cat "$WORK/no_output.stderr")"
fi

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
