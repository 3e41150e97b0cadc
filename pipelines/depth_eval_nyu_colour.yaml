# Diagnostic for the NYU row of docs/depth-completion.md: is the network hurt by the NYU sample's
# colour, which is not registered to its depth? The completers see the colour of `colour_folder`
# (tools/train/nyu_colour_ablation.sh writes a constant grey 640x480 NYU_color.ppm there); the
# sparse mask is still computed from the real colour, as in pipelines/depth_eval_real.yaml, so
# only the network's colour input differs between the two runs.
description: NYU raw frame, network vs nearest, with the network's colour input swapped
vars: {model: ../models/augplan_completion.onnx, data: ../../shared/data, colour_folder: "${data}/open3d_rgbd_samples/other_formats"}
seed: 5
stages:
  nyu:
    type: dataset.nyu_raw
    params: {folder: "${data}/open3d_rgbd_samples/other_formats", rgb: [NYU_color.ppm], depth: [NYU_depth.pgm],
             width: 320, height: 240}
  colour:
    type: dataset.nyu_raw
    params: {folder: "${colour_folder}", rgb: [NYU_color.ppm], depth: [NYU_depth.pgm], width: 320, height: 240}
  sparse:   {type: sparsify.gradient, inputs: {rgb: nyu.rgb, depth: nyu.depth}, params: {phi: 0.25, z_max: 6.0}}
  nearest:  {type: complete.nearest,  inputs: {rgb: colour.rgb, depth: sparse.depth}, params: {report_ms: false}}
  network:  {type: complete.network,  inputs: {rgb: colour.rgb, depth: sparse.depth}, params: {model: "${model}", report_ms: false}}
  eval_nearest: {type: eval.depth, inputs: {prediction: nearest.depth, truth: nyu.depth, sparse: sparse.depth}}
  eval_network: {type: eval.depth, inputs: {prediction: network.depth, truth: nyu.depth, sparse: sparse.depth}}
