"""Appearance families: the mix parser, defaults that render today's images, every family
renders with exact truth, camera jitter keeps the labels on the holes, scan textures by role."""

from __future__ import annotations

import dataclasses
import hashlib
import hashlib as _hl
import re
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import sim
from sim import LIGHTINGS, CameraLook, FamilyMix, FrameSpec, SimCamera, TreeSpec, random_frame, render_frame
from sim.barks import bark_look
from sim.families import (
    BACKGROUND_FAMILIES,
    BARK_FAMILIES,
    hard_negative_frames,
    heldout_textures,
    train_textures,
)
from sim.scans import ASSETS, BARK_SCANS
from sim.specs import sample_frame, sample_tree

ALL = FamilyMix.all()


def _md5(*arrays: np.ndarray) -> str:
    m = hashlib.md5()
    for a in arrays:
        m.update(np.ascontiguousarray(a).tobytes())
    return m.hexdigest()


# --------------------------------------------------------------- defaults are today's images

# md5 of (bayer, rgb, mask, holes, distractors, hidden, hole extents) of random_frame(i, lighting,
# scale=0.25, state="infested"), computed with the code before families existed (commit 9cbe69e)
_BEFORE = {
    0: ("overcast", "bc552622151c3987bf272db8e1731953"),
    1: ("direct_sun", "a5081d040d88504bcee9d5d9846dcd54"),
    3: ("underexposed", "fd4f56634c649fc19af01723cf41b221"),
}


@pytest.mark.parametrize("seed", sorted(_BEFORE))
def test_default_render_is_byte_identical_to_before_families(seed):
    lighting, digest = _BEFORE[seed]
    for families in (None, FamilyMix.classic()):
        f = random_frame(seed, lighting=lighting, scale=0.25, state="infested", families=families)
        assert _md5(f.bayer, f.rgb, f.trunk_mask, f.holes, f.distractors, f.hidden, f.hole_extent_px) == digest


def test_defaults_are_the_classic_look():
    tree = TreeSpec("t", "healthy", 0.3, 0.0, 1)
    frame = FrameSpec(2.0, "overcast", 1)
    assert (tree.bark_family, tree.scan_texture, tree.hole_looks) == ("plates", None, "classic")
    assert frame.background == "forest" and frame.camera_look == CameraLook()
    look = CameraLook()
    assert (look.wb_gains, look.gamma, look.exposure_jitter, look.noise_gain, look.motion_blur_px,
            look.vignetting, look.lens_k1, look.jpeg_quality) == ((1.0, 1.0, 1.0), 2.0, 1.0, 1.0, 0.0, 0.18, 0.0, None)


def test_a_mix_never_perturbs_the_samplers_draws():
    for seed in range(5):
        plain, mixed = np.random.default_rng(seed), np.random.default_rng(seed)
        a, b = sample_tree(plain, "x"), sample_tree(mixed, "x", families=ALL)
        assert (a.state, a.diameter_m, a.density_per_m2, a.seed) == (b.state, b.diameter_m, b.density_per_m2, b.seed)
        fa, fb = sample_frame(plain, a), sample_frame(mixed, b, families=ALL)
        assert (fa.distance_m, fa.seed, fa.azimuth_rad, fa.height_m) == (fb.distance_m, fb.seed, fb.azimuth_rad,
                                                                         fb.height_m)
        assert plain.random() == mixed.random()  # the stream stays aligned
        classic = np.random.default_rng(seed)
        assert sample_tree(classic, "x", families=FamilyMix.classic()) == a


# --------------------------------------------------------------- the mix and its text form

_subsets = {axis: st.lists(st.sampled_from(names), min_size=1, unique=True)
            for axis, names in (("bark", BARK_FAMILIES), ("background", BACKGROUND_FAMILIES), ("lighting", LIGHTINGS))}
_mixes = st.builds(FamilyMix, bark=_subsets["bark"].map(tuple), background=_subsets["background"].map(tuple),
                   lighting=_subsets["lighting"].map(tuple), camera_jitter=st.booleans(),
                   textures=st.lists(st.sampled_from(tuple(BARK_SCANS)), min_size=1, unique=True).map(tuple))


@settings(max_examples=200, deadline=None)
@given(mix=_mixes)
def test_mix_text_round_trips(mix):
    assert FamilyMix.parse(str(mix)) == mix
    assert str(FamilyMix.parse(str(mix))) == str(mix)


@settings(max_examples=200, deadline=None)
@given(left_out=st.lists(st.sampled_from(BARK_FAMILIES), min_size=1, max_size=4, unique=True),
       lights=st.lists(st.sampled_from(LIGHTINGS), min_size=1, unique=True), jitter=st.booleans())
def test_mix_exclusions_and_lists(left_out, lights, jitter):
    text = f"bark={','.join('-' + n for n in left_out)};lighting={','.join(lights)};jitter={'on' if jitter else 'off'}"
    mix = FamilyMix.parse(text)
    assert set(mix.bark) == set(BARK_FAMILIES) - set(left_out)
    assert set(mix.lighting) == set(lights) and mix.camera_jitter is jitter
    assert mix.background == BACKGROUND_FAMILIES and mix.textures == train_textures()  # the base: all


@settings(max_examples=300, deadline=None)
@given(text=st.text(alphabet=st.sampled_from(list("abcdeghiklnoprstuwx_=;,- ")), max_size=40))
def test_mix_parser_gives_a_mix_or_a_clear_error(text):
    try:
        mix = FamilyMix.parse(text)
    except ValueError as err:
        assert str(err)
    else:
        assert FamilyMix.parse(str(mix)) == mix


@pytest.mark.parametrize("text, message", [
    ("", "empty"),
    ("bark=pine", "unknown 'pine'"),
    ("colour=red", "unknown key 'colour'"),
    ("bark=plates;bark=flakes", "given twice"),
    ("bark=plates,-flakes", "mixes names and -names"),
    ("bark=-plates,-flakes,-furrowed,-smooth,-scan", "leaves nothing"),
    ("jitter=maybe", "jitter must be on or off"),
    ("bark", "not KEY=VALUE"),
    ("bark=plates;", "empty part"),
    ("textures=birch", "textures: unknown 'birch'"),
    ("bark=plates,plates", "repeats"),
])
def test_mix_errors_name_the_bad_part(text, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        FamilyMix.parse(text)


def test_named_mixes():
    classic = FamilyMix.classic()
    assert classic.is_classic and FamilyMix.parse("classic") == classic
    assert (classic.bark, classic.background, classic.lighting, classic.camera_jitter) == (
        ("plates",), ("forest",), LIGHTINGS, False)
    assert FamilyMix.parse("all") == ALL and not ALL.is_classic
    assert FamilyMix.parse("classic;lighting=direct_sun").bark == ("plates",)
    assert ALL.without("bark", "scan").bark == ("plates", "flakes", "furrowed", "smooth")
    with pytest.raises(ValueError, match="FamilyMix.bark"):
        FamilyMix(bark=("pine",), background=("forest",), lighting=LIGHTINGS, camera_jitter=False)
    with pytest.raises(ValueError, match="at least one"):
        FamilyMix(bark=(), background=("forest",), lighting=LIGHTINGS, camera_jitter=False)


# --------------------------------------------------------------- every family renders with exact truth


def _mix(**kw) -> FamilyMix:
    return dataclasses.replace(FamilyMix.all(), camera_jitter=False, **kw)


def _check_truth(f):
    h, w = f.trunk_mask.shape
    assert f.trunk_mask.any()
    assert np.array_equal(cv2.cvtColor(f.bayer, cv2.COLOR_BayerRGGB2RGB), f.rgb)
    xi, yi = np.round(f.holes[:, 0]).astype(int), np.round(f.holes[:, 1]).astype(int)
    assert ((xi >= 0) & (yi >= 0) & (xi < w) & (yi < h)).all()
    assert f.trunk_mask[yi, xi].all()


@pytest.mark.parametrize("family", BARK_FAMILIES)
def test_every_bark_family_renders(family):
    # (plates on the forest with every lighting and no jitter would be the classic mix itself)
    f = random_frame(21, state="infested", lighting="overcast", scale=0.125,
                     families=_mix(bark=(family,), background=("forest",), lighting=("overcast", "dappled")))
    assert f.tree.bark_family == family and f.tree.hole_looks == "varied"
    _check_truth(f)
    assert 10 < f.rgb[f.trunk_mask].mean() < 240


@pytest.mark.parametrize("background", BACKGROUND_FAMILIES)
def test_every_background_family_renders(background):
    f = random_frame(22, state="infested", lighting="direct_sun", scale=0.125,
                     families=_mix(bark=("plates",), background=(background,)))
    assert f.frame.background == background
    _check_truth(f)


def test_open_sky_is_bright_behind_a_backlit_trunk():
    f = random_frame(23, lighting="overcast", scale=0.125, families=_mix(background=("open_sky",)))
    g = cv2.cvtColor(f.rgb, cv2.COLOR_RGB2GRAY)
    assert g[~f.trunk_mask].mean() > 1.5 * g[f.trunk_mask].mean()


def test_foliage_in_front_hides_trunk_and_its_holes():
    rng = np.random.default_rng(5)
    tree = sample_tree(rng, "fol", "infested", families=_mix(bark=("plates",)))
    tree = dataclasses.replace(tree, density_per_m2=300.0)
    frame = dataclasses.replace(sample_frame(rng, tree, "overcast"), distance_m=1.5)
    plain = render_frame(tree, frame, scale=0.25)
    covered = [render_frame(tree, dataclasses.replace(frame, seed=frame.seed + k, background="foliage_front"),
                            scale=0.25) for k in range(4)]
    for f in covered:
        assert not (f.trunk_mask & ~plain.trunk_mask).any()  # twigs only take pixels away
        _check_truth(f)
    assert sum(int((plain.trunk_mask & ~f.trunk_mask).sum()) for f in covered) > 0
    assert min(len(f.holes) for f in covered) < len(plain.holes)


def test_bark_trunks_put_bark_coloured_trunks_behind():
    def frames(background):
        out = []
        for s in range(4):
            rng = np.random.default_rng(s)
            tree = dataclasses.replace(sample_tree(rng, "bt"), diameter_m=0.3)
            frame = dataclasses.replace(sample_frame(rng, tree, "overcast"), distance_m=3.5, offset_m=0.0,
                                        background=background)
            out.append(render_frame(tree, frame, scale=0.125))
        return out

    def bg_bark_share(f):  # background pixels whose colour is close to the trunk's median colour
        trunk = np.median(f.rgb[f.trunk_mask].astype(float), axis=0)
        d = np.linalg.norm(f.rgb[~f.trunk_mask].astype(float) - trunk, axis=1)
        return float((d < 25).mean())

    trunks = np.mean([bg_bark_share(f) for f in frames("bark_trunks")])
    assert trunks > np.mean([bg_bark_share(f) for f in frames("forest")])


# --------------------------------------------------------------- holes


def test_varied_holes_are_2_to_3p5_mm_and_mostly_darker_than_their_ring():
    rng = np.random.default_rng(31)
    tree = dataclasses.replace(sample_tree(rng, "v", "infested", families=_mix(bark=("plates",))), density_per_m2=300.0)
    frame = dataclasses.replace(sample_frame(rng, tree, "overcast"), distance_m=1.3)
    f = render_frame(tree, frame, scale=0.5)
    assert tree.hole_looks == "varied" and tree.hole_diameter_m == (0.002, 0.0035)
    r = f.holes[:, 2]
    fx, d = f.camera.fx_px, f.distance_m
    assert (r >= 0.5 * 0.002 * fx / (d + tree.diameter_m / 2) * 0.97).all()
    assert (r <= 0.5 * 0.0035 * fx / d * 1.03).all()
    assert r.max() > 0.5 * 0.003 * fx / d  # some above the classic 3 mm
    g = cv2.cvtColor(f.rgb, cv2.COLOR_RGB2GRAY).astype(float)
    darker = []
    for x, y, rr in f.holes:
        ys, xs = np.mgrid[0:g.shape[0], 0:g.shape[1]]
        dd = np.hypot(xs - x, ys - y)
        inner, ring = g[dd <= max(0.6 * rr, 0.75)], g[(dd >= 2 * rr + 1) & (dd <= 3.5 * rr + 2) & f.trunk_mask]
        if len(ring):
            darker.append(inner.mean() < np.median(ring) - 2)
    assert len(darker) >= 20 and np.mean(darker) >= 0.8


# --------------------------------------------------------------- camera jitter


def _scene(seed=41, k1=0.0, **look):
    rng = np.random.default_rng(seed)
    tree = dataclasses.replace(sample_tree(rng, "cam", "infested"), density_per_m2=300.0)
    frame = dataclasses.replace(sample_frame(rng, tree, "overcast"), distance_m=1.4, offset_m=0.12)
    return tree, dataclasses.replace(frame, camera_look=CameraLook(lens_k1=k1, **look))


@pytest.mark.parametrize("k1", [-0.35, 0.35])
def test_lens_distortion_moves_mask_and_holes_as_opencv_models_it(k1):
    tree, frame = _scene(k1=k1)
    plain = render_frame(tree, dataclasses.replace(frame, camera_look=CameraLook()), scale=0.25)
    bent = render_frame(tree, frame, scale=0.25)
    cam = bent.camera
    K = np.array([[cam.fx_px, 0, cam.cx_px], [0, cam.fy_px, cam.cy_px], [0, 0, 1]])
    dist = np.array([k1, 0, 0, 0], float)
    # holes: OpenCV's undistortPoints takes the distorted centres back to the undistorted ones
    matched = 0
    und = cv2.undistortPoints(bent.holes[:, None, :2].astype(np.float64), K, dist, P=K).reshape(-1, 2)
    for (x, y) in und:
        d = np.hypot(plain.holes[:, 0] - x, plain.holes[:, 1] - y)
        if len(d) and d.min() < 0.01:
            matched += 1
    assert matched >= 0.9 * len(bent.holes) and len(bent.holes) > 20
    # the mask: each distorted pixel shows the undistorted pixel OpenCV's model sends it to
    h, w = bent.trunk_mask.shape
    ys, xs = np.mgrid[0:h:3, 0:w:3]
    pts = np.stack([xs.ravel(), ys.ravel()], axis=1)[:, None, :].astype(np.float64)
    src = cv2.undistortPoints(pts, K, dist, P=K).reshape(-1, 2)
    si = np.clip(np.round(src).astype(int), 0, [w - 1, h - 1])
    agree = plain.trunk_mask[si[:, 1], si[:, 0]] == bent.trunk_mask[ys.ravel(), xs.ravel()]
    assert agree.mean() > 0.998
    assert not np.array_equal(plain.trunk_mask, bent.trunk_mask)
    _check_truth(bent)


def test_camera_look_changes_the_image_not_the_truth():
    tree, frame = _scene()
    plain = render_frame(tree, frame, scale=0.25)
    for look in (dict(wb_gains=(1.3, 1.0, 0.7)), dict(gamma=2.6), dict(exposure_jitter=0.6), dict(noise_gain=3.0),
                 dict(motion_blur_px=8.0, motion_blur_angle_rad=0.5), dict(vignetting=0.5), dict(jpeg_quality=60)):
        f = render_frame(tree, dataclasses.replace(frame, camera_look=CameraLook(**look)), scale=0.25)
        assert not np.array_equal(f.rgb, plain.rgb), look
        assert np.array_equal(f.holes, plain.holes) and np.array_equal(f.trunk_mask, plain.trunk_mask), look
        _check_truth(f)
    warm = render_frame(tree, dataclasses.replace(frame, camera_look=CameraLook(wb_gains=(1.4, 1.0, 0.7))), scale=0.25)
    assert warm.rgb[..., 0].mean() > plain.rgb[..., 0].mean() and warm.rgb[..., 2].mean() < plain.rgb[..., 2].mean()


def test_jittered_mix_draws_varied_camera_looks():
    looks = [sample_frame(np.random.default_rng(s), sample_tree(np.random.default_rng(s), "j"),
                          families=ALL).camera_look for s in range(40)]
    assert len({lk.gamma for lk in looks}) == 40
    assert 5 < sum(lk.lens_k1 != 0 for lk in looks) < 35 and 5 < sum(lk.jpeg_quality is not None for lk in looks) < 35
    no_jitter = dataclasses.replace(ALL, camera_jitter=False)
    assert sample_frame(np.random.default_rng(0), sample_tree(np.random.default_rng(0), "j"),
                        families=no_jitter).camera_look == CameraLook()


def test_camera_look_validates():
    with pytest.raises(ValueError, match="gamma"):
        CameraLook(gamma=5.0)
    with pytest.raises(ValueError, match="jpeg_quality"):
        CameraLook(jpeg_quality=0)
    with pytest.raises(ValueError, match="wb_gains"):
        CameraLook(wb_gains=(1.0, 1.0))  # type: ignore[arg-type]


# --------------------------------------------------------------- scan textures: roles, scale, hard negatives


def test_scan_trees_draw_train_textures_unless_the_mix_asks_for_heldout():
    assert set(train_textures()) and set(heldout_textures()) and not set(train_textures()) & set(heldout_textures())
    scan = _mix(bark=("scan",))
    drawn = {sample_tree(np.random.default_rng(s), "s", families=scan).scan_texture for s in range(60)}
    assert drawn == set(train_textures())
    held = dataclasses.replace(scan, textures=heldout_textures())
    drawn = {sample_tree(np.random.default_rng(s), "s", families=held).scan_texture for s in range(60)}
    assert drawn == set(heldout_textures())
    assert FamilyMix.parse("bark=scan;textures=heldout").textures == heldout_textures()


def test_scan_texture_is_mapped_at_its_physical_width():
    for name, scan in BARK_SCANS.items():
        tree = TreeSpec("s", "healthy", 0.4, 0.0, 3, bark_family="scan", scan_texture=name)
        look = bark_look(tree)
        assert look.tile_m == pytest.approx(scan.width_m)
        assert look.levels[0].shape == (1024, 1024, 4)
        # the tile holds the scan's linear colour relative to the look's colour, highlights unclipped
        tile = look.levels[0][..., :3].reshape(-1, 3)
        assert (tile == 255).mean() < 0.002
        colour = cv2.imread(str(ASSETS / "bark" / scan.colour_file))[..., ::-1].reshape(-1, 3) / 255.0
        lin_mean = np.where(colour <= 0.04045, colour / 12.92, ((colour + 0.055) / 1.055) ** 2.4).mean(axis=0)
        assert tile.mean(axis=0) / 127.5 * look.rgb == pytest.approx(lin_mean, rel=0.02)
    with pytest.raises(ValueError, match="scan_texture"):
        TreeSpec("s", "healthy", 0.4, 0.0, 3, bark_family="scan")
    with pytest.raises(ValueError, match="scan_texture"):
        TreeSpec("s", "healthy", 0.4, 0.0, 3, scan_texture="bark014")


def test_hard_negative_frames_are_hole_free_real_bark():
    tex = heldout_textures()[0]
    frames = hard_negative_frames(tex, distance_m=1.5, count=2, scale=0.125)
    assert len(frames) == 2
    for f in frames:
        assert f.tree.bark_family == "scan" and f.tree.scan_texture == tex and f.tree.texture_scale == 1.0
        assert f.tree.state == "healthy" and len(f.holes) == 0 and len(f.distractors) == 0
        assert f.distance_m == 1.5 and f.trunk_mask.mean() > 0.1
    spread = hard_negative_frames(tex, count=3, scale=0.05)
    assert [f.distance_m for f in spread] == sorted(f.distance_m for f in spread)
    with pytest.raises(ValueError, match="unknown texture"):
        hard_negative_frames("birch", count=1)


def test_sources_list_every_asset_with_its_sha256():
    for folder in ("bark", "background"):
        text = (ASSETS / folder / "SOURCES.md").read_text()
        files = sorted(p for p in (ASSETS / folder).iterdir() if p.suffix in (".jpg", ".png"))
        assert files
        for p in files:
            digest = _hl.sha256(p.read_bytes()).hexdigest()
            assert p.name in text and digest in text, p.name
    bark = (ASSETS / "bark" / "SOURCES.md").read_text()
    for name, scan in BARK_SCANS.items():
        row = next(line for line in bark.splitlines() if line.startswith(f"| {name} "))
        assert f"| {scan.role} |" in row and "CC0" in row


def test_package_exports():
    assert sim.FamilyMix is FamilyMix and sim.BARK_FAMILIES == BARK_FAMILIES and callable(sim.hard_negative_frames)
    assert Path(sim.__file__).parent / "assets" == ASSETS
    assert SimCamera().width_px == 2048
