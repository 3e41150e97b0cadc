# Tests of the training tools (tools/train). CI never retrains the shipped model. Each script skips
# (exit 77) when /usr/bin/python3 lacks what it needs (torch, numpy, yaml).

# A shell test script run from the repository root with the augplan binary and a scratch folder.
function(augplan_train_test name script scratch)
  add_test(NAME ${name}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:augplan_cli> ${CMAKE_CURRENT_BINARY_DIR}/${scratch}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS train SKIP_RETURN_CODE 77 TIMEOUT 300)
endfunction()

# Smoke training: a tiny data set written by pipelines/make_training_set.yaml, a few optimiser
# steps, the check that the loss on a fixed batch went down; checkpoint/resume; fine-tuning start.
augplan_train_test(test_train_smoke smoke_train.sh smoke_data)
# Real-domain training data (issue 16): split kept, deterministic loader, mixed smoke training.
augplan_train_test(test_train_real_data real_data.sh real_data)
# Calibration of the Laplace scale on generated train-split worlds (tools/train/calibrate.py --generated).
augplan_train_test(test_train_calibrate_generated calibrate_check.sh calibrate_generated)

# The asymmetric near-range loss of train.py --far-penalty (issue 12), on hand-made pixels.
add_test(NAME test_train_far_penalty
  COMMAND sh -c "/usr/bin/python3 -c 'import torch, numpy' 2>/dev/null || exit 77; /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_far_penalty.py ${PROJECT_SOURCE_DIR}")
set_tests_properties(test_train_far_penalty PROPERTIES LABELS train SKIP_RETURN_CODE 77 TIMEOUT 120)
