# The nvd executable as a user runs it: bash scripts called as `bash SCRIPT NVD SOURCE_DIR`
# (tests/cli/harness.sh); the GPU stages run under lavapipe with the validation layer.
function(nvd_add_cli_test name script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:nvd> ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endfunction()

nvd_add_cli_test(cli_reconstruct reconstruct_cli_test.sh)
nvd_add_cli_test(cli_batch batch_test.sh)
# One end-to-end reconstruct under validation + synchronization validation: 0 messages, with
# proof that the layer loads and that its messages would be seen.
nvd_add_cli_test(cli_validation validation_test.sh)
# Same input, same options: byte-identical outputs run after run and for 1 or 2 CPU threads.
nvd_add_cli_test(cli_determinism determinism_test.sh)
# Every ```sh block of docs/guide.md, in order, as a user runs them (about a minute on 2 cores).
nvd_add_cli_test(cli_guide guide_test.sh)
# SIGINT/SIGTERM/SIGKILL at several stages: OUTDIR stays the older complete result, no
# temporary folder is left (SIGKILL's is cleared by the next run).
nvd_add_cli_test(cli_interrupt interrupt_test.sh)
# The progress display: plain stage lines when piped; on a pseudo-terminal, a running stage
# redrawn in place, then the same finished lines (reconstruct and batch).
nvd_add_cli_test(cli_progress progress_test.sh)
# Device memory budget / host memory limit exceeded: one error line naming the limit, exit 1.
nvd_add_cli_test(cli_limits limits_test.sh)
# `nvd dataset`: two seeds at R=64, resume (skip, rebuild a missing or damaged file
# identically), test seeds and split-crossing ranges refused, bad arguments.
if(TARGET nvd_train_dataset)
  nvd_add_cli_test(cli_dataset dataset_test.sh)
endif()
# `nvd gt`: faces on one surface merged by default (fuse.brep's 4 sphere faces), the same ids
# in every file it writes; --keep-faces keeps the file's faces.
nvd_add_cli_test(cli_gt gt_cli_test.sh)
# `nvd normals`: a bare box's estimated normals unit and outward, --score, an open sheet, bad input.
nvd_add_cli_test(cli_normals normals_cli_test.sh)
