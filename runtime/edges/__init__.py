"""The onboard runtime's I/O edges: where frames come in and results go out.

``camera`` (Aravis, GigE Vision) and ``frames`` (image folders) are the frame sources,
``acquisition`` the thread and newest-frame buffer between a source and the loop; ``link`` is
MAVLink, ``store`` the SQLite result store, ``spray`` the paint valve, ``notify`` systemd."""
