"""The real outdoor panoramas of the ``photo`` background family: catalogue and SOURCES.md agree,
default draws use train-role panoramas only, a mix (``photos=heldout``) asks for the heldout ones."""

from __future__ import annotations

import dataclasses
import hashlib
import re

import numpy as np
import pytest

from sim.background import (
    choose_photo_background,
    photo_background_choices,
    render_background_family,
)
from sim.families import FamilyMix, heldout_photos, train_photos
from sim.lighting import Light
from sim.render import render_frame
from sim.scans import (
    ASSETS,
    PHOTO_BACKGROUNDS,
    PhotoBackground,
    photo_background,
    photo_background_names,
    scan_names,
)
from sim.specs import FrameSpec, sample_frame, sample_tree

FOLDER = ASSETS / "background"
LIGHT = Light(ambient=0.6, sun=1.0, bump=0.5, ambient_rgb=np.ones(3, np.float32), sun_rgb=np.ones(3, np.float32),
              gain=1.0, dappled=False, cast_shadows=True)
SHAPE = (24, 32)


def _photo(seed: int, ctx: dict | None = None) -> np.ndarray:
    return render_background_family("photo", np.random.default_rng(seed), SHAPE, LIGHT, 1.0, ctx or {})


def _only(seed: int, name: str) -> np.ndarray:
    return _photo(seed, {"photo_backgrounds": (name,)})


def _used(seed: int, img: np.ndarray) -> list[str]:
    """Which panoramas give exactly ``img`` for this seed (every other draw is the same whichever)."""
    return [n for n in PHOTO_BACKGROUNDS if np.array_equal(img, _only(seed, n))]


def test_catalogue_roles():
    assert PHOTO_BACKGROUNDS["forest_slope"].role == "train"
    train, heldout = photo_background_names("train"), photo_background_names("heldout")
    assert "forest_slope" in train and len(train) >= 2 and len(heldout) >= 1
    assert set(train) | set(heldout) == set(photo_background_names()) == set(PHOTO_BACKGROUNDS)
    assert not set(train) & set(heldout)
    assert photo_background_choices() == train
    with pytest.raises(ValueError, match="role must be one of"):
        photo_background_names("test")
    with pytest.raises(ValueError, match="role must be one of"):
        PhotoBackground("x", "x.jpg", "validation", "")
    assert scan_names("heldout")  # the bark catalogue is untouched


def test_sources_md_lists_every_panorama_with_its_role_and_sha256():
    text = (FOLDER / "SOURCES.md").read_text()
    rows = text.splitlines()
    listed = sorted(p.name for p in FOLDER.iterdir() if p.suffix == ".jpg")
    assert listed == sorted(b.file for b in PHOTO_BACKGROUNDS.values())  # no stray file, none missing
    for name, entry in PHOTO_BACKGROUNDS.items():
        role_row = next(r for r in rows if r.startswith(f"| {name} |"))
        assert f"| {entry.role} |" in role_row and "CC0" in role_row and entry.file in role_row, name
        file_row = next(r for r in rows if r.startswith(f"| {entry.file} |"))
        digest = hashlib.sha256((FOLDER / entry.file).read_bytes()).hexdigest()
        assert digest in file_row, entry.file
        assert "CC0" in file_row and re.search(r"@ [0-9a-f]{40} : `hdri/\w+_1k\.hdr`", file_row), entry.file
        assert len(re.findall(r"\b[0-9a-f]{64}\b", file_row)) == 2  # the committed file's and the source's
    # every role row names a catalogued panorama
    role_rows = [r.split("|")[1].strip() for r in rows if re.match(r"\| \w+ \| (train|heldout) \|", r)]
    assert sorted(role_rows) == sorted(PHOTO_BACKGROUNDS)


def test_every_panorama_loads_and_the_cache_holds_them_all():
    for name in PHOTO_BACKGROUNDS:
        pano = photo_background(name)
        assert pano.shape == (512, 1024, 3) and pano.dtype == np.float32 and not pano.flags.writeable
        assert 0.02 < float(np.median(pano)) < 0.6  # tone-mapped like forest_slope, not black or blown
    assert photo_background.cache_info().maxsize >= len(PHOTO_BACKGROUNDS)
    assert all(photo_background(n) is photo_background(n) for n in PHOTO_BACKGROUNDS)


def test_choice_is_a_draw_among_the_names_and_checks_them():
    names = photo_background_names()
    picks = {choose_photo_background(np.random.default_rng(s), names) for s in range(200)}
    assert picks == set(names)
    assert choose_photo_background(np.random.default_rng(3), ("dikhololo_night",)) == "dikhololo_night"
    with pytest.raises(ValueError, match="'birch_wood'"):
        choose_photo_background(np.random.default_rng(0), ("forest_slope", "birch_wood"))
    with pytest.raises(ValueError, match="at least one"):
        choose_photo_background(np.random.default_rng(0), ())
    with pytest.raises(ValueError, match="tuple of names"):
        choose_photo_background(np.random.default_rng(0), "forest_slope")
    with pytest.raises(ValueError, match="'nowhere'"):
        _photo(0, {"photo_backgrounds": ("nowhere",)})
    with pytest.raises(ValueError, match="photo_backgrounds"):
        FrameSpec(distance_m=2.0, lighting="overcast", seed=0, background="photo", photo_backgrounds=("nowhere",))
    with pytest.raises(ValueError, match="photo_backgrounds"):
        FrameSpec(distance_m=2.0, lighting="overcast", seed=0, photo_backgrounds="forest_slope")  # type: ignore


def test_default_draws_use_train_panoramas_only():
    train = set(photo_background_names("train"))
    seen = set()
    for seed in range(12):
        used = _used(seed, _photo(seed))
        assert len(used) == 1 and used[0] in train, (seed, used)
        seen.add(used[0])
    assert seen == train  # both train panoramas do come up


def test_a_mix_asks_for_heldout_panoramas():
    heldout = photo_background_names("heldout")
    assert heldout_photos() == heldout and train_photos() == photo_background_names("train")
    assert FamilyMix.all().photos == train_photos()
    mix = FamilyMix.parse("background=photo;photos=heldout")
    assert mix.photos == heldout and "photos=heldout" in str(mix) and FamilyMix.parse(str(mix)) == mix
    assert FamilyMix.parse("photos=immenstadter_horn").photos == ("immenstadter_horn",)
    assert FamilyMix.parse("photos=all").photos == tuple(PHOTO_BACKGROUNDS)
    assert mix.as_dict()["photos"] == list(heldout)
    with pytest.raises(ValueError, match="photos: unknown 'nowhere'"):
        FamilyMix.parse("photos=nowhere")
    with pytest.raises(ValueError, match="FamilyMix.photos"):
        dataclasses.replace(mix, photos=())
    # the sampled frame carries the mix's panoramas; the render draws among them only
    seen = set()
    for seed in range(8):
        ctx = {"photo_backgrounds": heldout}
        used = _used(seed, _photo(seed, ctx))
        assert len(used) == 1 and used[0] in heldout, (seed, used)
        seen.add(used[0])
    assert seen == set(heldout)
    rng = np.random.default_rng(5)
    tree = sample_tree(rng, "t", families=mix)
    frame = sample_frame(rng, tree, "overcast", families=mix)
    assert frame.background == "photo" and frame.photo_backgrounds == heldout
    other = sample_frame(np.random.default_rng(5), tree, "overcast", families=FamilyMix.parse("background=forest"))
    assert other.photo_backgrounds == ()  # only a photo frame carries them


def test_the_frames_panoramas_reach_the_render():
    rng = np.random.default_rng(11)
    mix = FamilyMix.parse("background=photo")
    tree = sample_tree(rng, "t", families=mix)
    frame = sample_frame(rng, tree, "overcast", families=mix)

    def render(name: str):
        return render_frame(tree, dataclasses.replace(frame, photo_backgrounds=(name,)), scale=0.1)

    a, b = render("forest_slope"), render("immenstadter_horn")
    assert np.array_equal(a.trunk_mask, b.trunk_mask)
    outside = ~a.trunk_mask.astype(bool)
    assert not np.array_equal(a.rgb[outside], b.rgb[outside])  # the background changed
