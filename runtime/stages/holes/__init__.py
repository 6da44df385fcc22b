"""Hole detectors. Every detector is a callable ``detect(gray_or_rgb, trunk, ...) -> Holes`` so
nothing downstream knows which one ran."""
