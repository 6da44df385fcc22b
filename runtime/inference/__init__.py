"""ONNX models onboard: the ONNX Runtime session (``session``) and the model contract written into
each file's metadata by ``export/`` and checked at load (``contract``)."""
