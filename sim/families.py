"""Appearance families: what the real world varies, as named sets an evaluation can hold out.

Three family axes, each a tuple of names:

- bark (``BARK_FAMILIES``): ``plates`` (the classic look: overlapping spruce scales), ``flakes``
  (fine thin flakes), ``furrowed`` (vertical ridges and deep furrows), ``smooth`` (young bark:
  smooth with lenticels and fine cracks), ``scan`` (CC0 photo-scanned bark textures mapped on the
  cylinder at their physical scale; ``sim.scans``);
- background (``BACKGROUND_FAMILIES``): ``forest`` (the classic out-of-focus forest),
  ``open_sky`` (bright sky behind, the trunk backlit), ``bark_trunks`` (other trunks of bark colour
  and texture at other distances, some close and fairly sharp), ``foliage_front`` (branches and
  needles in front of the trunk: they occlude it in the mask), ``photo`` (crops of real CC0
  outdoor panoramas, ``sim.scans.PHOTO_BACKGROUNDS``);
- lighting: ``sim.camera.LIGHTINGS``.

A ``FamilyMix`` names a subset of each axis, whether the camera look is jittered (white balance,
gamma, exposure, noise, motion blur, vignetting, lens distortion, JPEG), which scan textures a
``scan`` tree may draw and which panoramas a ``photo`` frame may show (by default the ``train``
ones only of both). ``FamilyMix.classic()`` is today's
single look: with it (or with no mix at all) every sampler and writer produces exactly what it
did before families existed. Any other mix also varies the holes (``hole_looks="varied"``: plain
discs, pits with a lighter rim, boring dust, pits in cracks, half-hidden pits, on dark and on
bright bark, 2-3.5 mm across).

Text form (``FamilyMix.parse`` / ``str``), for command lines::

    classic | all | [classic;|all;]KEY=VALUE[;KEY=VALUE...]
    KEY    bark | background | lighting | jitter | textures | photos
    VALUE  all | NAME[,NAME...] | -NAME[,-NAME...]   ("-x" = all but x)
    jitter on | off;  textures, photos: train | heldout | all | NAMES | -NAMES

Keys left out take the base's value (``all`` unless the text starts with ``classic;``), e.g.
``bark=plates,flakes;background=all;lighting=-dappled`` is every background, every lighting but
dappled, two bark families, camera jitter on, the train textures and panoramas.

New draws for a mix come from generators derived from the tree's and the frame's seed, never from
the sampler's generator: a mix changes how a tree looks, not which trees and frames are drawn.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from .camera import LIGHTINGS, CameraLook
from .scans import BARK_SCANS, PHOTO_BACKGROUNDS, photo_background_names, scan_names

BARK_FAMILIES: tuple[str, ...] = ("plates", "flakes", "furrowed", "smooth", "scan")
BACKGROUND_FAMILIES: tuple[str, ...] = ("forest", "open_sky", "bark_trunks", "foliage_front", "photo")
LIGHTING_FAMILIES: tuple[str, ...] = LIGHTINGS
HOLE_LOOKS: tuple[str, ...] = ("classic", "varied")
TEXTURE_SETS: tuple[str, ...] = ("train", "heldout", "all")
AXES: dict[str, tuple[str, ...]] = {"bark": BARK_FAMILIES, "background": BACKGROUND_FAMILIES,
                                    "lighting": LIGHTING_FAMILIES}
_KEYS = ("bark", "background", "lighting", "jitter", "textures", "photos")
_TRUE, _FALSE = ("on", "true", "yes", "1"), ("off", "false", "no", "0")
_TREE_SALT, _FRAME_SALT = 0xFA_B1, 0xFA_F2  # derived generators: [seed, salt]


def train_textures() -> tuple[str, ...]:
    """Scan textures that training scenes may use."""
    return scan_names("train")


def heldout_textures() -> tuple[str, ...]:
    """Scan textures kept out of training: evaluation's real hole-free bark."""
    return scan_names("heldout")


def train_photos() -> tuple[str, ...]:
    """Outdoor panoramas that training scenes may show behind the trunk."""
    return photo_background_names("train")


def heldout_photos() -> tuple[str, ...]:
    """Panoramas kept out of training: evaluation's real backgrounds no model has seen."""
    return photo_background_names("heldout")


def _canonical(names, universe: tuple[str, ...], what: str) -> tuple[str, ...]:
    names = tuple(names)
    if isinstance(names, str) or not all(isinstance(n, str) for n in names):
        raise ValueError(f"{what}: expected a tuple of names, got {names!r}")
    unknown = [n for n in names if n not in universe]
    if unknown:
        raise ValueError(f"{what}: unknown {', '.join(repr(n) for n in unknown)}; known: {', '.join(universe)}")
    if not names:
        raise ValueError(f"{what}: needs at least one of {', '.join(universe)}")
    return tuple(n for n in universe if n in names)


@dataclass(frozen=True)
class FamilyMix:
    """Which families a sampler draws from (each axis: a non-empty subset, stored in canonical
    order), whether the camera look is jittered, the scan textures ``scan`` trees may use and the
    panoramas ``photo`` frames may show."""

    bark: tuple[str, ...]
    background: tuple[str, ...]
    lighting: tuple[str, ...]
    camera_jitter: bool
    textures: tuple[str, ...] = dataclasses.field(default_factory=train_textures)
    photos: tuple[str, ...] = dataclasses.field(default_factory=train_photos)

    def __post_init__(self) -> None:
        for axis, universe in AXES.items():
            object.__setattr__(self, axis, _canonical(getattr(self, axis), universe, f"FamilyMix.{axis}"))
        object.__setattr__(self, "textures", _canonical(self.textures, tuple(BARK_SCANS), "FamilyMix.textures"))
        object.__setattr__(self, "photos", _canonical(self.photos, tuple(PHOTO_BACKGROUNDS), "FamilyMix.photos"))
        if not isinstance(self.camera_jitter, bool):
            raise ValueError(f"FamilyMix.camera_jitter must be True or False, got {self.camera_jitter!r}")

    @classmethod
    def classic(cls) -> "FamilyMix":
        """Today's single look: plates, the forest background, every lighting, no camera jitter."""
        return cls(bark=("plates",), background=("forest",), lighting=LIGHTINGS, camera_jitter=False)

    @classmethod
    def all(cls) -> "FamilyMix":
        """Every family of every axis, camera jitter on, the train textures and panoramas."""
        return cls(bark=BARK_FAMILIES, background=BACKGROUND_FAMILIES, lighting=LIGHTINGS, camera_jitter=True)

    @property
    def is_classic(self) -> bool:
        return self == FamilyMix.classic()

    def without(self, axis: str, family: str) -> "FamilyMix":
        """This mix with one family of one axis left out (leave-one-family-out training)."""
        if axis not in AXES:
            raise ValueError(f"axis must be one of {', '.join(AXES)}, got {axis!r}")
        kept = tuple(n for n in getattr(self, axis) if n != family)
        return dataclasses.replace(self, **{axis: kept})  # type: ignore[arg-type]

    def families_of(self, axis: str) -> tuple[str, ...]:
        if axis not in AXES:
            raise ValueError(f"axis must be one of {', '.join(AXES)}, got {axis!r}")
        return getattr(self, axis)

    @classmethod
    def parse(cls, text: str) -> "FamilyMix":
        """A mix from its text form (module doc); a clear ValueError naming the bad part otherwise."""
        if not isinstance(text, str):
            raise ValueError(f"family mix must be text, got {type(text).__name__}")
        parts = [p.strip() for p in text.strip().split(";")]
        if parts and parts[0] in ("classic", "all"):
            base = cls.classic() if parts[0] == "classic" else cls.all()
            parts = parts[1:]
        else:
            base = cls.all()
        if not text.strip():
            raise ValueError("family mix is empty; expected 'classic', 'all' or KEY=VALUE;... (keys: "
                             f"{', '.join(_KEYS)})")
        values: dict[str, object] = {}
        for part in parts:
            if not part:
                raise ValueError(f"family mix {text!r}: empty part (two ';' in a row or a trailing ';')")
            key, eq, value = (s.strip() for s in part.partition("="))
            if not eq:
                raise ValueError(f"family mix {text!r}: part {part!r} is not KEY=VALUE (keys: {', '.join(_KEYS)}; "
                                 "'classic' or 'all' may only come first)")
            if key not in _KEYS:
                raise ValueError(f"family mix {text!r}: unknown key {key!r}; keys: {', '.join(_KEYS)}")
            if key in values:
                raise ValueError(f"family mix {text!r}: key {key!r} given twice")
            if key == "jitter":
                if value.lower() not in _TRUE + _FALSE:
                    raise ValueError(f"family mix {text!r}: jitter must be on or off, got {value!r}")
                values["camera_jitter"] = value.lower() in _TRUE
            elif key == "textures":
                values["textures"] = _parse_textures(value, text)
            elif key == "photos":
                values["photos"] = _parse_photos(value, text)
            else:
                values[key] = _parse_names(value, AXES[key], f"family mix {text!r}: {key}")
        return dataclasses.replace(base, **values)  # type: ignore[arg-type]

    def __str__(self) -> str:
        parts = [f"{axis}={_names_text(getattr(self, axis), universe)}" for axis, universe in AXES.items()]
        parts.append(f"jitter={'on' if self.camera_jitter else 'off'}")
        tex = {scan_names("train"): "train", scan_names("heldout"): "heldout", tuple(BARK_SCANS): "all"}
        parts.append(f"textures={tex.get(self.textures, ','.join(self.textures))}")
        pho = {photo_background_names("train"): "train", photo_background_names("heldout"): "heldout",
               tuple(PHOTO_BACKGROUNDS): "all"}
        parts.append(f"photos={pho.get(self.photos, ','.join(self.photos))}")
        return ";".join(parts)

    def as_dict(self) -> dict:
        return {"bark": list(self.bark), "background": list(self.background), "lighting": list(self.lighting),
                "camera_jitter": self.camera_jitter, "textures": list(self.textures), "photos": list(self.photos),
                "text": str(self)}


def _names_text(names: tuple[str, ...], universe: tuple[str, ...]) -> str:
    return "all" if names == universe else ",".join(names)


def _parse_names(value: str, universe: tuple[str, ...], where: str) -> tuple[str, ...]:
    if value == "all":
        return universe
    items = [v.strip() for v in value.split(",")]
    if not value or any(not v for v in items):
        raise ValueError(f"{where}: empty name in {value!r}; expected all, NAME[,NAME...] or -NAME[,-NAME...]")
    negated = [v.startswith("-") for v in items]
    if any(negated) and not all(negated):
        raise ValueError(f"{where}: mixes names and -names in {value!r}; use one or the other")
    names = [v[1:] if v.startswith("-") else v for v in items]
    unknown = [n for n in names if n not in universe]
    if unknown:
        raise ValueError(f"{where}: unknown {', '.join(repr(n) for n in unknown)}; known: {', '.join(universe)}")
    if len(set(names)) != len(names):
        raise ValueError(f"{where}: a name repeats in {value!r}")
    chosen = tuple(n for n in universe if (n not in names) == all(negated))
    if not chosen:
        raise ValueError(f"{where}: {value!r} leaves nothing; keep at least one of {', '.join(universe)}")
    return chosen


def _parse_textures(value: str, text: str) -> tuple[str, ...]:
    if value in ("train", "heldout"):
        return scan_names(value)
    return _parse_names(value, tuple(BARK_SCANS), f"family mix {text!r}: textures")


def _parse_photos(value: str, text: str) -> tuple[str, ...]:
    if value in ("train", "heldout"):
        return photo_background_names(value)
    return _parse_names(value, tuple(PHOTO_BACKGROUNDS), f"family mix {text!r}: photos")


def parse_mix(text: str) -> FamilyMix:
    """``FamilyMix.parse`` as a plain function (argparse ``type=``)."""
    return FamilyMix.parse(text)


# ---------------------------------------------------------------- draws for a mix


def _pick(rng: np.random.Generator, names: tuple[str, ...]) -> str:
    return names[int(rng.integers(len(names)))]


def tree_look(tree_seed: int, mix: FamilyMix, diameter_m: float) -> dict[str, object]:
    """TreeSpec fields a non-classic mix changes, drawn from a generator derived from the tree's seed."""
    rng = np.random.default_rng([tree_seed, _TREE_SALT])
    family = _pick(rng, mix.bark)
    look: dict[str, object] = {
        "bark_family": family,
        "hole_looks": "varied",
        "hole_diameter_m": (0.002, 0.0035),
        # grey .. reddish, and dark .. bright bark (holes on dark bark are the hard case)
        "bark_tone": float(rng.uniform(0.0, 1.0)),
        "bark_brightness": float(np.exp(rng.uniform(math.log(0.3), math.log(1.6)))),
        "lichen_cover": float(rng.uniform(0.0, 0.45) * (rng.random() < 0.8)),
        "moss_cover": float(rng.uniform(0.0, 0.5) * (rng.random() < 0.7)),
        "dust_fraction": float(rng.uniform(0.05, 0.6)),
        "hidden_fraction": float(rng.uniform(0.05, 0.35)),
    }
    scale = {"plates": (0.015, 0.034), "flakes": (0.008, 0.02), "furrowed": (0.02, 0.06),
             "smooth": (0.02, 0.05), "scan": (0.025, 0.025)}[family]
    look["plate_size_m"] = float(rng.uniform(*scale) * (1.0 + 0.5 * (diameter_m - 0.4)))
    if family == "scan":
        look["scan_texture"] = _pick(rng, mix.textures)
        look["texture_scale"] = float(np.exp(rng.uniform(math.log(0.8), math.log(1.25))))
        look["bark_brightness"] = float(np.exp(rng.uniform(math.log(0.55), math.log(1.4))))
        look["lichen_cover"] = float(rng.uniform(0.0, 0.15))  # the photo has its own
        look["moss_cover"] = float(rng.uniform(0.0, 0.25))
    return look


def frame_look(frame_seed: int, mix: FamilyMix, lighting_given: bool, lighting: str) -> dict[str, object]:
    """FrameSpec fields a non-classic mix changes (background, camera look, the lighting when the
    caller left it to the draw and the classic draw is outside the mix), from a generator derived
    from the frame's seed."""
    rng = np.random.default_rng([frame_seed, _FRAME_SALT])
    out: dict[str, object] = {"background": _pick(rng, mix.background)}
    if not lighting_given and lighting not in mix.lighting:
        from .specs import LIGHTING_WEIGHTS

        names = list(mix.lighting)
        p = np.array([LIGHTING_WEIGHTS[n] for n in names])
        out["lighting"] = names[int(rng.choice(len(names), p=p / p.sum()))]
    out["camera_look"] = draw_camera_look(rng) if mix.camera_jitter else CameraLook()
    if out["background"] == "photo":  # which panoramas it may show (drawn at render time, last)
        out["photo_backgrounds"] = mix.photos
    if out["background"] == "open_sky":  # backlit: the sun behind the trunk, exposure set by the sky
        out["sun_azimuth_rad"] = float(rng.choice([-1.0, 1.0]) * rng.uniform(2.2, 3.0))
        out["exposure_scale"] = float(rng.uniform(0.45, 0.9))
    return out


def draw_camera_look(rng: np.random.Generator) -> CameraLook:
    """A jittered camera: off white balance (R and B gains ~ x exp(N(0, 0.12))), gamma 1.6-2.6,
    exposure x0.4-1.6, noise x1-3, motion blur of 1-8 px on a third of frames, vignetting
    0.05-0.5, lens distortion (k1 within +-0.4) on half, a JPEG round trip (quality 55-95) on half."""
    wb = tuple(float(np.exp(rng.normal(0.0, 0.12))) if c != 1 else 1.0 for c in range(3))
    blur = rng.random() < 0.33
    distort = rng.random() < 0.5
    jpeg = rng.random() < 0.5
    return CameraLook(
        wb_gains=(wb[0], wb[1], wb[2]),
        gamma=float(rng.uniform(1.6, 2.6)),
        exposure_jitter=float(np.exp(rng.uniform(math.log(0.4), math.log(1.6)))),
        noise_gain=float(np.exp(rng.uniform(0.0, math.log(3.0)))),
        motion_blur_px=float(rng.uniform(1.0, 8.0)) if blur else 0.0,
        motion_blur_angle_rad=float(rng.uniform(-math.pi, math.pi)) if blur else 0.0,
        vignetting=float(rng.uniform(0.05, 0.5)),
        lens_k1=float(rng.uniform(-0.4, 0.4)) if distort else 0.0,
        jpeg_quality=int(rng.integers(55, 96)) if jpeg else None,
    )


# ---------------------------------------------------------------- evaluation helpers


def frame_families(tree, frame) -> dict[str, str]:
    """The families one rendered frame belongs to (for dataset records)."""
    return {"bark": tree.bark_family, "background": frame.background, "lighting": frame.lighting}


def hard_negative_frames(texture: str, distance_m: float | None = None, count: int = 4, seed: int = 0,
                         lightings: tuple[str, ...] = ("overcast", "direct_sun", "dappled", "overcast"),
                         scale: float = 1.0, background: str = "forest", diameter_m: float = 0.4,
                         texture_scale: float = 1.0, camera=None) -> list:
    """``count`` frames of a healthy trunk covered by the real bark ``texture`` at its physical
    scale (x ``texture_scale``, 1 = the width in ``sim.scans.BARK_SCANS``; e.g. 0.7 and 1.4 to
    bracket an estimated width): no holes, no knots, resin, lichen or moss, the classic camera.
    ``distance_m`` is camera to bark (a number, or the frames spread evenly 1.2-2.8 m when None);
    lightings cycle. Each SimFrame has the truth (mask, zero holes, distance, camera); the bark
    area a frame shows is 0.5 * pi * d^2 * w * h / (fx * fy) as the runtime computes it."""
    from .camera import SimCamera
    from .render import render_frame
    from .specs import TreeSpec, sample_frame

    if texture not in BARK_SCANS:
        raise ValueError(f"unknown texture {texture!r}; known: {', '.join(BARK_SCANS)}")
    if count < 0:
        raise ValueError(f"count must be >= 0, got {count}")
    if not lightings or any(light not in LIGHTINGS for light in lightings):
        raise ValueError(f"lightings must be some of {', '.join(LIGHTINGS)}, got {lightings!r}")
    if background not in BACKGROUND_FAMILIES:
        raise ValueError(f"background must be one of {', '.join(BACKGROUND_FAMILIES)}, got {background!r}")
    cam = camera or SimCamera()
    frames = []
    for k in range(count):
        rng = np.random.default_rng([seed, 0x4E6, k, sum(map(ord, texture))])
        tree = TreeSpec(tree_id=f"neg_{texture}_{k}", state="healthy", diameter_m=diameter_m, density_per_m2=0.0,
                        seed=int(rng.integers(0, 2**31 - 1)), bark_family="scan", scan_texture=texture,
                        texture_scale=texture_scale, bark_brightness=1.0, lichen_cover=0.0, moss_cover=0.0,
                        knots_per_m2=0.0, resin_per_m2=0.0, lichen_dots_per_m2=0.0, crack_marks_per_m2=0.0)
        d = distance_m if distance_m is not None else 1.2 + 1.6 * (k + 0.5) / max(count, 1)
        frame = dataclasses.replace(sample_frame(rng, tree, lightings[k % len(lightings)]), distance_m=round(d, 4),
                                    offset_m=0.0, tilt_rad=0.0, lean_rad=0.0, background=background)
        frames.append(render_frame(tree, frame, cam, scale=scale))
    return frames
