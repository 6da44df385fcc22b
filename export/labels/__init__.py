"""Label files as the labelling tools export them (CVAT, Label Studio, Roboflow): COCO masks for the
trunk (``coco``, with ``rle`` for its run-length masks) and YOLO txt boxes for the holes (``yolo_txt``).

numpy and OpenCV only (no pycocotools, no torch): the fast test tier reads them."""
