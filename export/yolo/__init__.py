"""YOLOv7 / YOLOv7-tiny hole detector, training side: plain-torch model, data, loss, training,
ONNX export in the official layouts. Heavy (torch); never imported by runtime/."""
