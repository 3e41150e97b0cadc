# Smoke training of the depth-completion network (tools/train): a tiny data set written by
# pipelines/make_training_set.yaml, a few optimiser steps, and the check that the loss on a
# fixed batch went down. CI never retrains the shipped model. Skips (exit 77) when
# /usr/bin/python3 has no torch.
add_test(NAME test_train_smoke
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/smoke_train.sh $<TARGET_FILE:augplan_cli>
          ${CMAKE_CURRENT_BINARY_DIR}/smoke_data
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_train_smoke PROPERTIES LABELS train SKIP_RETURN_CODE 77 TIMEOUT 300)

# Real-domain training data (issue 16): split kept, deterministic loader, mixed smoke training.
add_test(NAME test_train_real_data
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/real_data.sh $<TARGET_FILE:augplan_cli>
          ${CMAKE_CURRENT_BINARY_DIR}/real_data
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_train_real_data PROPERTIES LABELS train SKIP_RETURN_CODE 77 TIMEOUT 300)

# The asymmetric near-range loss of train.py --far-penalty (issue 12), on hand-made pixels.
add_test(NAME test_train_far_penalty
  COMMAND sh -c "/usr/bin/python3 -c 'import torch, numpy' 2>/dev/null || exit 77; /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_far_penalty.py ${PROJECT_SOURCE_DIR}")
set_tests_properties(test_train_far_penalty PROPERTIES LABELS train SKIP_RETURN_CODE 77 TIMEOUT 120)

# Calibration of the Laplace scale on generated train-split worlds (tools/train/calibrate.py --generated).
add_test(NAME test_train_calibrate_generated
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_check.sh $<TARGET_FILE:augplan_cli>
          ${CMAKE_CURRENT_BINARY_DIR}/calibrate_generated
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(test_train_calibrate_generated PROPERTIES LABELS train SKIP_RETURN_CODE 77 TIMEOUT 300)
