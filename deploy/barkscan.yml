# barkscan onboard config (installed as /etc/barkscan/barkscan.yml; see deploy/README.md).
# Every key is documented in the dataclass that owns its section; relative paths are relative to this file.
intrinsics: /opt/barkscan/calib/blackfly_s_25mm.yaml
segmentation:
  model: /opt/barkscan/models/trunk-lraspp-mnv3.onnx
classifier:
  calibration: /opt/barkscan/calib/classifier.yaml
holes:
  detector: mser
store:
  path: /var/lib/barkscan/barkscan.sqlite       # StateDirectory=barkscan
camera:
  device_id: null                 # or "PointGrey-<serial>" (FLIR's Aravis vendor alias)
  pixel_format: BayerRG8
  exposure_auto: true
  gain_auto: true
  frame_rate_hz: 5.0
  trigger: free                   # free | software
  packet_size_bytes: 9000         # jumbo frames on the camera port; 0 = negotiate
  throughput_limit_bytes_s: 0     # DeviceLinkThroughputLimit; 0 = leave as is
link:
  url: /dev/ttyAMA0               # TELEM2 of the flight controller (or udpout:HOST:PORT)
  baud: 921600
  system_id: 1
  tree_marker: capture            # capture = IMAGE_START/STOP_CAPTURE from the mission; mission = MISSION_CURRENT
  signing_key_file: null          # /etc/barkscan/signing.key (32 bytes or 64 hex), same key as the autopilot
spray:
  armed: false                    # arm only with the sprayer fitted and tested
  threshold_cm: 0.8
  max_range_m: 4.0
  actuator: servo                 # servo (DO_SET_SERVO) | relay (DO_SET_RELAY) | actuator (DO_SET_ACTUATOR, PX4)
  instance: 9
  pwm_on_us: 1900
  pwm_off_us: 1100
  pulse_s: 0.5
service:
  run_key: ""                     # "" = one run key per mission (new upload or MAV_CMD_USER_1); a restart resumes it
  max_images_per_tree: 3          # a tree closes after 3 frames when the mission asks for 0 (= until STOP);
                                  # hover >= 3 frame times at the farthest distance (docs/frames-per-hover.md)
