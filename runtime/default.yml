# barkscan embedded default config. Paths are relative to the project root.
# Every key is documented in the dataclass that owns its section (see runtime/config.py);
# a wrong key or value stops start-up with one line naming this file, the key and what is allowed.

# camera calibration (calib/*.yaml), scaled to each frame; a campaign.json camera block overrides it
intrinsics: calib/blackfly_s_25mm.yaml

# GigE camera (runtime/edges/camera.py)
camera:
  device_id: null
  pixel_format: BayerRG8
  exposure_auto: true
  exposure_us: 2000.0
  gain_auto: true
  gain_db: 0.0
  frame_rate_hz: 10.0
  trigger: free
  packet_size_bytes: 0
  throughput_limit_bytes_s: 0
  packet_resend: true
  buffers: 4
  pop_timeout_s: 0.5
  stall_timeout_s: 3.0
  reconnect_min_s: 0.5
  reconnect_max_s: 8.0

# frame folders (runtime/edges/frames.py): pixel_format null = RGB8 for 3-channel files, else campaign/calibration Bayer pattern; fixed_distance_m when no sidecar distance
frames:
  pixel_format: null
  fixed_distance_m: null
  sidecar: frames.csv

# trunk model (runtime/stages/segmentation.py); preprocessing comes from the model contract
segmentation:
  model: models/trunk-lraspp-mnv3.onnx
  threads: 2
  threshold: 0.5
  min_coverage: 0.01
  close_area_ratio: 0.7
  fill_holes: true
  input_hw: null
  # the inspected trunk is the one at the LiDAR distance (runtime/stages/segmentation.py)
  select_by_distance: true
  trunk_diameter_min_m: 0.1
  trunk_diameter_max_m: 0.9
  width_tolerance: 0.1
  valley_probability: 0.92
  valley_rise_logit: 1.0
  sharpness_edge_ratio: 0.6
  sharpness_width_px: 512

# hole detectors (runtime/stages/holes/): mser (thesis ch. 4), yolov7, or their fusion
holes:
  detector: yolov7
  mser:
    target_radius_px: 4.0
    nominal_hole_radius_px: 3.6
    hole_diameter_min_m: 0.0015
    hole_diameter_max_m: 0.003
    clahe_clip_limit: 0.8
    clahe_tile: 8
    delta: 2
    min_area_px: 5
    max_area_px: 2000
    max_variation: 0.5
    min_diversity: 0.1
    circularity_min: 0.4
    circularity_supersample: 4
    ring_inflation_px: 1.5
    ring_contrast_min: 20.0
    hist_intersection_max: 0.2
    hist_bins: 256
    dark_ratio: 0.5
    dark_reference: trunk
    min_score: 0.4
    isolation_level: 0.5
    isolation_extent_max: 1.3
    bark_plane_shape: true
    view_cos_min: 0.25
    threads: 2
  yolov7:
    model: models/holes-yolov7-tiny-p3-int8.onnx  # P3 head only, 4.5 px holes, int8 (fp32: calib/p3/; three heads: calib/tiny/)
    threads: 2
    conf_threshold: 0.4
    iou_threshold: 0.45
    expected_hole_px: 0.0
    model_hole_px: 0.0  # trained hole diameter px of files without barkscan metadata (official exports)
    working_hole_px: 0.0  # > 0: scale holes to this size instead of the model's trained size (speed knob)
    min_scale: 0.25
    max_scale: 4.0
    tile_px: 320
    overlap_px: 32
    batch: 1  # tiles per ONNX Runtime run (dynamic-batch files); 1 measured fastest on 2 cores
    tile_workers: 2  # tiles run at once, each on threads / tile_workers ORT threads (same detections; 0.83x wall)
    mask_tiles: true  # only the tiles that own a trunk-mask pixel (false: the trunk's whole bounding box)
    downscale: linear  # how tiles shrink where scale < 1: linear (detect.py) or area (box average, as training shrinks)
    fit_tiles: true  # files of dynamic input size (export --dynamic-size): rectangular tiles fitted to the trunk
    anchors: []  # raw-layout files without metadata: [[w,h, w,h, w,h] P3, P4, P5] px, as in the model's cfg
  fusion:  # holes.detector: fusion; YOLOv7 and MSER run with their own sections above
    rule: agree
    yolov7_low: 0.25
    pair_px: 3.0
    yolov7_model: models/holes-yolov7-tiny.onnx  # the fusion's own YOLOv7 file (its fit in calib/classifier.yaml); null: holes.yolov7.model

# frame gates (runtime/stages/quality.py): a failed gate keeps the frame with its reason, not counted
quality:
  max_distance_age_s: 0.5
  min_distance_m: 0.3
  max_distance_m: 8.0
  hole_diameter_m: 0.0025
  min_hole_radius_px: 1.0
  min_trunk_coverage: 0.02
  min_trunk_width_px: 16.0
  clip_level: 250
  max_clipped_fraction: 0.25
  min_mean_level: 20.0
  min_sharpness: 0.0  # blur gate off: the measure cannot see blur under sensor noise (docs/quality-2026-12-25-sharpness-gate.md)
  sample_width_px: 512
  min_hole_cnr: 0.0  # holes vs the sensor noise (half the bark level / noise of a hole-sized mean); 0 = off
  cnr_window_px: 384  # full-resolution window around the trunk centre where it is measured
  max_smear_hole_diameters: 0.5  # drone motion x exposure time across the line of sight; 0 = off; unknown passes

# tree classifier (runtime/stages/diagnosis.py): poisson-gamma (area-aware, default) or folded-normal (thesis); calibration from calib/fit_classifier.py
classifier:
  kind: poisson-gamma
  calibration: calib/classifier.yaml
  cm_infested: 0.8
  cm_healthy: 0.2
  prior_infested: 0.5
  min_images: 2  # usable frames a healthy call needs (one frame's failure must not clear an infested tree)
  min_area_m2: 0.1
  min_hole_score: null

# SQLite result store (runtime/edges/store.py); path null = REPORT_DIR/barkscan.sqlite for diagnose
store:
  path: null
  busy_timeout_s: 10.0

# evidence kept onboard (runtime/edges/evidence.py): per tree a few trunk crops (JPEG) and every counted hole's
# patch (PNG, full resolution) in dir (null = <folder of the store file>/evidence), within budget_mb (0 = none);
# at the budget or a full disk evidence stops (STATUSTEXT and log, once) and diagnosing goes on
evidence:
  enabled: true
  budget_mb: 200
  trunk_crops_per_tree: 3
  trunk_crop_max_side_px: 640
  hole_patch_px: 64
  full_frames: false
  dir: null

# MAVLink (runtime/edges/link/)
link:
  url: udpout:127.0.0.1:14550
  baud: 921600
  system_id: 1
  component_id: 191
  camera_component_id: 100
  autopilot_component_id: 1
  heartbeat_hz: 1.0
  signing_key_file: null
  signing_passphrase_file: null
  signing_link_id: 1
  distance_max_age_s: 0.5
  pose_max_age_s: 1.0
  tree_marker: capture
  camera_vendor: FLIR
  camera_model: Blackfly S barkscan
  param_encoding: c_cast

# paint spray (runtime/edges/spray.py)
spray:
  armed: false
  threshold_cm: 0.8
  max_range_m: 4.0
  actuator: servo
  instance: 9
  actuator_index: 1
  pwm_on_us: 1900
  pwm_off_us: 1100
  pulse_s: 0.5
  ack_timeout_s: 1.0
  retries: 3

# onboard service (runtime/service.py)
service:
  notify: true
  run_key: ''  # '' = one run key per mission (new upload or MAV_CMD_USER_1); a fixed key keeps every flight in one run
  buffer_frames: 2
  status_interval_s: 2.0
  max_images_per_tree: 0
  mission_range_m: 8.0
