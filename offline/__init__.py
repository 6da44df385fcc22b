"""Offline tools over the onboard runtime: ``diagnose`` folders and campaigns of images, write the
``report`` (CSV, GeoJSON, HTML with ``charts``), and ``evaluate`` detections against truth.

May import ``runtime``; never ``sim``, ``export``, ``calib``, ``bench`` or ``devtools``."""
