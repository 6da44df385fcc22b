"""Training side of the trunk stage (thesis ch. 3): plain-PyTorch models (DeepLabV3-ResNet50,
LR-ASPP MobileNetV3-Large, torchvision parameter names), a COCO loader, augmentation, training,
ONNX export with the model contract and a parity check, int8 quantization, model cards.

Submodules import torch; ``cli`` does not (until a command runs).
"""
