# barkscan embedded default config. Paths are relative to the project root.
# Every key is documented in the dataclass that owns its section (see runtime/config.py).
intrinsics: calib/blackfly_s_25mm.yaml
holes:
  detector: mser
