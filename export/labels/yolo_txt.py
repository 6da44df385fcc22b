"""YOLO txt datasets as Roboflow and CVAT export them: where the images and labels are.

* **data.yaml** (Ultralytics / YOLOv5-v7, Roboflow's "YOLOv5/v7 PyTorch", CVAT's "Ultralytics YOLO"):
  ``train`` / ``val`` / ``test`` are image folders, lists of them, or ``.txt`` files listing images;
  ``names`` a list or a mapping ``{0: hole}`` (its keys must be 0..n-1), or ``nc`` alone. Roboflow
  writes ``train: ../train/images`` (relative to a folder above the one it ships in) and names the
  validation folder ``valid``: an entry that does not exist as written is looked for with its
  leading folders dropped one by one, relative to ``path`` (if given) and to the file's folder.
* **obj.data** (CVAT's "YOLO 1.1", darknet): ``classes = N``, ``train = data/train.txt``,
  ``valid = ...``, ``names = data/obj.names`` (one class a line); the list files name images
  as ``data/obj_train_data/x.jpg`` with the labels beside them (``x.txt``). The ``data/`` prefix
  is the darknet working folder: found the same way.

A list file's missing image is an ``InputError`` naming the list file and line. Labels of an image
are ``labels/`` in place of the last ``images/`` of its path (the Ultralytics rule), else the
``.txt`` beside it; none means no objects (a background image).
"""

from __future__ import annotations

from pathlib import Path

from runtime.errors import InputError

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")


def locate(entry: str | Path, bases: list[Path]) -> Path | None:
    """The existing file or folder ``entry`` names: as written (absolute) or relative to one of
    ``bases``, then with its leading folders (``..``, ``data``, ...) dropped one by one."""
    p = Path(str(entry).strip().replace("\\", "/"))
    if p.is_absolute():
        if p.exists():
            return p
        parts = p.parts[1:]
    else:
        parts = p.parts
    for k in range(len(parts)):
        for base in bases:
            cand = base.joinpath(*parts[k:])
            if cand.exists():
                return cand.resolve()
    return None


def read_list(path: Path, bases: list[Path]) -> tuple[Path, ...]:
    """The images a ``train.txt``-style list names, each found with ``locate`` (relative to the
    list's folder first)."""
    try:
        lines = path.read_text(encoding="utf-8-sig").splitlines()
    except OSError as err:
        raise InputError(f"{path}: unreadable image list ({err})") from err
    out = []
    for lineno, line in enumerate(lines, 1):
        text = line.strip()
        if not text or text.startswith("#"):
            continue
        found = locate(text, [path.parent, *bases])
        if found is None or not found.is_file():
            raise InputError(f"{path}:{lineno}: image {text!r} not found (looked beside the list and in "
                             f"{', '.join(str(b) for b in bases)})")
        if found.suffix.lower() not in IMAGE_SUFFIXES:
            raise InputError(f"{path}:{lineno}: {text!r} is not an image ({', '.join(IMAGE_SUFFIXES)})")
        out.append(found)
    if not out:
        raise InputError(f"{path}: the image list is empty")
    return tuple(out)


def split_entry(entry, bases: list[Path], where: Path) -> tuple[Path, ...]:
    """One data.yaml / obj.data split: folders as they are, list files expanded to their images.
    An entry found nowhere is kept as written below the first base (the loader then says which
    folder is missing)."""
    entries = entry if isinstance(entry, list) else [entry]
    out: list[Path] = []
    for e in entries:
        if not isinstance(e, (str, Path)) or not str(e).strip():
            raise InputError(f"{where}: split entry {e!r} is not a path")
        found = locate(e, bases)
        if found is None:
            out.append(Path(e) if Path(e).is_absolute() else bases[0] / e)
        elif found.is_file() and found.suffix.lower() == ".txt":
            out.extend(read_list(found, bases))
        else:
            out.append(found)
    return tuple(out)


def class_names(names, nc, where: Path) -> list[str]:
    """``names`` as a list (from a list, or a mapping whose keys are 0..n-1), or ``nc`` numbered ones."""
    if isinstance(names, dict):
        try:
            keys = sorted(int(k) for k in names)
        except (TypeError, ValueError):
            raise InputError(f"{where}: names mapping keys must be class numbers 0..n-1, got {list(names)}") from None
        if keys != list(range(len(keys))):
            raise InputError(f"{where}: names mapping keys must be 0..{len(keys) - 1}, got {keys}")
        by_int = {int(k): v for k, v in names.items()}
        names = [by_int[k] for k in keys]
    if names is not None and not isinstance(names, list):
        raise InputError(f"{where}: names must be a list or a mapping, got {type(names).__name__}")
    if not names:
        try:
            n = int(nc or 0)
        except (TypeError, ValueError):
            raise InputError(f"{where}: nc={nc!r} is not a number") from None
        if n < 1:
            raise InputError(f"{where}: needs 'names' (list or mapping) or 'nc'")
        names = [str(i) for i in range(n)]
    if nc is not None and str(nc).strip():
        try:
            n = int(nc)
        except (TypeError, ValueError):
            raise InputError(f"{where}: nc={nc!r} is not a number") from None
        if n != len(names):
            raise InputError(f"{where}: nc={nc} but {len(names)} names")
    return [str(n) for n in names]


def read_darknet(path: Path) -> dict:
    """CVAT's YOLO 1.1 ``obj.data`` as a data.yaml-like mapping: train / val (``valid``) as given,
    names read from the names file."""
    data: dict = {}
    for lineno, line in enumerate(path.read_text(encoding="utf-8-sig").splitlines(), 1):
        text = line.split("#", 1)[0].strip()
        if not text:
            continue
        key, sep, value = text.partition("=")
        if not sep:
            raise InputError(f"{path}:{lineno}: expected 'key = value', got {line.strip()!r}")
        data[key.strip()] = value.strip()
    names_entry = data.get("names", "obj.names")
    names_file = locate(names_entry, [path.parent])
    if names_file is None or not names_file.is_file():
        raise InputError(f"{path}: names file {names_entry!r} not found beside it")
    names = [n.strip() for n in names_file.read_text(encoding="utf-8-sig").splitlines() if n.strip()]
    out = {"names": names, "nc": data.get("classes")}
    for key, split in (("train", "train"), ("valid", "val"), ("val", "val"), ("test", "test")):
        if data.get(key):
            out[split] = data[key]
    return out
