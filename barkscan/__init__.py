"""The ``barkscan`` command line: one dispatcher above the onboard runtime, the offline and dev
tools, the simulator, the training side, calibration and benchmarks (``barkscan.cli``)."""
