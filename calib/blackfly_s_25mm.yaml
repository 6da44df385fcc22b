# FLIR Blackfly S BFS-PGE-51S5C (Sony IMX250, 2448x2048, 3.45 um pixels) with a 25 mm lens,
# mounted in portrait: images are 2048 wide x 2448 high. Nominal pinhole values:
# f = 25 mm / 3.45 um = 7246.4 px; FOV 2*atan(1024/7246) = 16.1 deg (h), 2*atan(1224/7246) = 19.2 deg (v).
# Replace with a checkerboard calibration of the real unit (calib/ scripts) when available.
camera: BFS-PGE-51S5C + 25mm, portrait
width_px: 2048
height_px: 2448
fx_px: 7246.4
fy_px: 7246.4
cx_px: 1024.0
cy_px: 1224.0
bayer_pattern: BayerRG8
