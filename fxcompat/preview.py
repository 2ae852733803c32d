"""The preview rig: what `fxcompat render lab.fx` fills in that a dropped-in effect leaves unset,
and the list of every guess it made.

FX Composer and RenderMonkey showed any effect on a preview object at once; a course's effect
names its matrices `matWorldViewProj`, `xWorld` or `g_mWorld` and leaves its light and
textures to the host, so on its own it draws nothing. The rig sets, for the parameters the
current technique reads and nobody gave:

- **transforms**, by SAS semantic and then by name (`fxcompat.naming`): World, View,
  Projection, their products, inverses and inverse transposes, per model, from the model's
  world matrix and the scene's camera; transposed for an effect that writes `mul(M, v)`
  (`fxcompat.preview_code`). An unset matrix that names no transform becomes identity (a
  skinned effect's bones then show the bind pose);
- **the camera and the key light**: the eye at the camera's position; one white key light
  from the upper left front (its direction pointing to the light or the way it travels, as the
  effect's code reads it), a moderate grey ambient, white specular with power 32;
- **SAS annotations**: `Object = "PointLight0"` with a POSITION / DIRECTION / colour semantic,
  `UIWidget = "Color"` (a visible colour), `UIName` when the name says nothing, and
  `UIMin`..`UIMax`: a value is kept inside the range, and a parameter with a range and no role
  gets the middle of it (on the `UIStep` grid);
- **textures** (`fxcompat.preview_textures`): the `ResourceName` file beside the effect, a D3DX
  texture shader's texels, or a placeholder for the texture's role and sampler type;
- **the model** (`choose_model`, for `render` without `--model`): the particle cloud for an
  effect that writes PSIZE, the full-screen quad for one that draws in clip space, the sphere
  otherwise.

Never touched: a value, texture or parameter file the scene or the command line gives, and a
parameter with a default initializer (transforms aside, which `scene.set_transforms` has always
set per model). Each guess is a `Binding` with the line `render` prints; `Scene.strict` (the
scene key `strict`, `--strict`) turns the rig off, leaving unset parameters zero and unset
textures black, as XNA does.
"""

from __future__ import annotations

import weakref
from collections.abc import Iterator, Mapping
from typing import Any

import numpy as np
import numpy.typing as npt

from fxcompat.diagnostics import FxError
from fxcompat.naming import (
    Role,
    Transform,
    names_filter_weights,
    role_of,
    texture_role_of,
    transform_of,
    words,
)
from fxcompat.preview_code import draws_in_clip_space, light_senses, matrix_orientations
from fxcompat.preview_textures import (
    annotation,
    fill_texture_shader,
    load_resource,
    placeholder,
    resource_file,
    resource_name,
    shader_function,
    shader_size,
)
from fxcompat.records import record
from fxcompat.runtime import Effect
from fxcompat.scene import transform_values
from fxcompat.scene_file import Camera, Matrix, Scene
from fxcompat.types import Array, Kind, Sampler, Scalar, Texture, Vector
from fxcompat.types import Matrix as MatrixType

F64 = npt.NDArray[np.float64]

# How a binding was recognised, as `--json` lists it.
BY = (
    "semantic",
    "name",
    "annotation",
    "placeholder",
    "texture shader",
    "resource",
    "model",
    "vertex input",
)

# The rig's values. The key light is upper left front of the origin (the side the default
# camera at (0, 0, 3) sees), white; KEY_TOWARD points from the origin to it.
KEY_LIGHT_POSITION = (-2.0, 2.0, 2.0)
KEY_TOWARD = tuple(np.array([-1.0, 1.0, 1.0]) / np.sqrt(3.0))
WHITE = 1.0
AMBIENT = 0.2
SPECULAR_POWER = 32.0
LIGHT_RANGE = 25.0
# Colours with no role, in order of declaration: light grey, then hues a checker or a blend
# of two of them shows apart.
PALETTE = (
    ((0.8, 0.8, 0.8), "light grey"),
    ((0.9, 0.55, 0.2), "orange"),
    ((0.25, 0.5, 0.9), "blue"),
    ((0.35, 0.75, 0.35), "green"),
)
_MODEL_NOTES = {
    "particles": "no --model: the vertex shader writes PSIZE, so the effect draws the built-in "
    "particle cloud (--model particles), point sprites on as XNA's particle systems set them",
    "quad": "no --model: every pass draws in clip space (no vertex shader, or one that hands "
    "POSITION on unchanged), so the effect draws the full-screen quad (--model quad)",
    "sphere": "no --model: the vertex shader transforms positions, so the effect draws the "
    "built-in sphere (--model sphere)",
}


@record(frozen=True, slots=True)
class Binding:
    # One guess: the parameter it set (None for the model), what it set it to in a few words,
    # how the rig knew (one of BY), and the line `render` prints for it.
    parameter: str | None
    guess: str
    by: str
    text: str

    def as_json(self) -> dict[str, str | None]:
        return {"parameter": self.parameter, "guess": self.guess, "by": self.by, "text": self.text}


def _binding(parameter: str, guess: str, by: str, reason: str) -> Binding:
    return Binding(parameter, guess, by, f"{parameter} ← {guess} ({reason})")


# ---- the model --------------------------------------------------------------------------------


def choose_model(compiled: Any, technique: str | None = None) -> tuple[str, Binding]:
    """The built-in model `render` draws an effect on without `--model`: 'particles' for an
    effect whose vertex shader writes PSIZE (as before the rig), 'quad' when every pass of
    the technique draws in clip space, else 'sphere'; with the note saying so."""
    if any(p.interface.writes_point_size for p in compiled.translation.passes):
        model = "particles"
    else:
        effect = Effect(compiled)  # no GL context is made: only the reference evaluator runs
        if technique is not None:
            effect.current_technique = effect.techniques[technique]
        cameras = [n for n, p in transform_plan(effect, set()).items() if p.transform is not None]
        model = "quad" if draws_in_clip_space(effect, cameras) else "sphere"
    return model, model_binding(model)


def model_binding(model: str) -> Binding:
    return Binding(None, f"the built-in {model}", "model", _MODEL_NOTES[model])


def content_binding(note: str) -> Binding:
    """A note of the content stage as a guess: a vertex input filled in
    (`content.completion`: "TEXCOORD1 ← TEXCOORD0 (the mesh has one UV set)", by "vertex
    input", the channel its parameter) or what the particle cloud was made of (by "model")."""
    head, arrow, tail = note.partition(" ← ")
    if not arrow:
        return Binding(None, "the particle cloud's values", "model", note)
    guess, paren, _ = tail.rpartition(" (") if tail.endswith(")") else (tail, "", "")
    return Binding(head.split()[0], guess if paren else tail, "vertex input", note)


# ---- what the technique reads -----------------------------------------------------------------


def read_parameters(effect: Effect) -> tuple[set[str], dict[str, tuple[str, list[str]]]]:
    """The uniforms the current technique's passes read, and the textures: parameter ->
    (the dimension a sampler reads it as, the samplers reading it)."""
    uniforms: set[str] = set()
    textures: dict[str, tuple[str, list[str]]] = {}
    for effect_pass in effect.current_technique.passes:
        try:
            interface = effect_pass.glsl.interface
        except FxError:  # a fixed-function pass: drawing it is the error
            continue
        uniforms.update(u.name for u in interface.uniforms)
        for binding in interface.samplers:
            name = binding.texture or binding.sampler
            entry = textures.setdefault(name, (binding.dimension, []))
            if binding.sampler not in entry[1]:
                entry[1].append(binding.sampler)
    return uniforms, textures


def explicit_names(scene: Scene) -> set[str]:
    """The parameters the scene (or the command line) gives itself."""
    return {v.name for v in scene.values} | {t.name for t in scene.textures}


# ---- filling in -------------------------------------------------------------------------------


def fill_unset(scene: Scene, effect: Effect, leave: frozenset[str] = frozenset()) -> list[Binding]:
    """Set what the current technique reads and nobody gave (see the module docstring), but
    not the parameters in `leave`; returns a `Binding` for each guess, in declaration order.
    Transforms are noted here and set per model by `pose`."""
    explicit = explicit_names(scene) | leave
    uniforms, textures = read_parameters(effect)
    plan = transform_plan(effect, explicit)
    sense = _light_senses(effect, explicit)
    palette = iter(PALETTE)
    bindings: list[Binding] = []
    for parameter in effect.parameters:
        name = parameter.name
        if name in explicit:
            continue
        if name in plan and name in uniforms:
            bindings.append(plan[name].binding(name, scene.camera is not None))
        elif name in textures:
            found = _texture_binding(scene, effect, parameter, *textures[name])
            bindings.extend(found)
        elif name in uniforms and parameter.declaration.default is None:
            value = _value(scene, effect, parameter, sense, palette)
            if value is not None:
                parameter.set_value(value[0])
                bindings.append(value[1])
    return bindings


def _light_senses(effect: Effect, explicit: set[str]) -> dict[str, str]:
    """Which way the code reads each light direction the rig may set (`light_senses`)."""
    names = []
    for parameter in effect.parameters:
        found = _role(parameter) if parameter.name not in explicit else None
        if found is not None and found[0].kind == "light_direction":
            names.append(parameter.name)
    return light_senses(effect.model.typed, names)


# ---- transforms -------------------------------------------------------------------------------


@record(frozen=True, slots=True)
class Planned:
    # How one matrix parameter is set per model: the transform its semantic or name means
    # (None: it names none and is set to identity), whether the effect's mul(M, v) wants it
    # transposed, how it was recognised, and the semantic it was recognised by.
    transform: Transform | None
    transposed: bool
    by: str
    semantic: str | None = None

    def binding(self, name: str, camera: bool = True) -> Binding:
        if self.transform is None:
            return _binding(name, "identity", "placeholder", "it names no transform")
        guess = self.transform.describe()
        if not camera and set(self.transform.factors) & {"view", "projection"}:
            guess += " (identity: no camera, so the models are in clip space)"
        reason = f"by semantic {self.semantic}" if self.by == "semantic" else "by name"
        if self.transposed:
            guess += ", transposed"
            reason += "; the effect writes mul(M, v)"
        return _binding(name, guess, self.by, reason)


_ORIENTATIONS: weakref.WeakKeyDictionary[Any, dict[str, str]] = weakref.WeakKeyDictionary()


def transform_plan(effect: Effect, explicit: set[str]) -> dict[str, Planned]:
    """The matrix parameters the rig sets per model, by name: those whose SAS semantic or
    name is a transform, and the unset ones without a default that name none (identity)."""
    typed = effect.model.typed
    if typed not in _ORIENTATIONS:
        _ORIENTATIONS[typed] = matrix_orientations(typed)
    orientations = _ORIENTATIONS[typed]
    plan = {}
    for parameter in effect.parameters:
        t = parameter.type
        element = t.element if isinstance(t, Array) else t
        if parameter.name in explicit or not isinstance(element, MatrixType):
            continue
        semantic = parameter.semantic
        found = transform_of(semantic) if semantic and not isinstance(t, Array) else None
        by = "semantic"
        if found is None and not isinstance(t, Array):
            found, by = transform_of(parameter.name), "name"
        if found is None and parameter.declaration.default is not None:
            continue
        column = orientations.get(parameter.name) == "column"
        plan[parameter.name] = Planned(found, column and found is not None, by, semantic)
    return plan


def pose(effect: Effect, scene: Scene, world: Matrix) -> None:
    """Set the planned transforms of `effect` for one model at `world`."""
    values = transform_values(world, scene.camera, scene.size)
    for name, planned in transform_plan(effect, explicit_names(scene)).items():
        parameter = effect.parameters[name]
        shape = np.shape(parameter.value)
        if planned.transform is None:
            parameter.set_value(np.broadcast_to(np.eye(4)[: shape[-2], : shape[-1]], shape))
            continue
        matrix = transform_matrix(planned.transform, values)
        if planned.transposed:
            matrix = matrix.T
        parameter.set_value(matrix[: shape[0], : shape[1]])


def transform_matrix(transform: Transform, values: Mapping[str, F64]) -> F64:
    """The 4x4 value of `transform` from `scene.transform_values`: its own entry where it has
    one (WORLDVIEWPROJECTION, VIEWINVERSE...), so a name and the semantic it means get the
    same bits; else the product of WORLD, VIEW and PROJECTION, inverted and transposed."""
    key = "".join(f.upper() for f in transform.factors)
    matrix: F64 = values[key] if key in values else np.eye(4)
    if key not in values:
        for factor in transform.factors:
            matrix = matrix @ values[factor.upper()]
    if transform.inverse and transform.transpose and key + "INVERSETRANSPOSE" in values:
        return values[key + "INVERSETRANSPOSE"]
    if transform.inverse:
        if key + "INVERSE" in values:
            matrix = values[key + "INVERSE"]
        else:
            try:
                matrix = np.asarray(np.linalg.inv(matrix), dtype=np.float64)
            except np.linalg.LinAlgError:  # a flattening world (scale 0), as transform_values
                matrix = np.asarray(np.linalg.pinv(matrix), dtype=np.float64)
    return np.asarray(matrix.T if transform.transpose else matrix, dtype=np.float64)


# ---- values -----------------------------------------------------------------------------------


def _role(parameter: Any) -> tuple[Role, str, str] | None:
    """The role of a numeric parameter, how it was known (a BY) and the reason the note gives:
    its SAS semantic (with a light `Object` annotation), UIWidget Color, its name, its UIName."""
    annotations = parameter.annotations
    semantic = (parameter.semantic or "").upper()
    light_object = _light_object(annotations)
    if light_object is not None and semantic in _LIGHT_SEMANTICS:
        kind = _LIGHT_SEMANTICS[semantic]
        space = str(annotation(annotations, "space") or "world").lower()
        return (
            Role(kind, light_object, "view" if space == "view" else "world"),
            "annotation",
            (f"SAS Object {annotation(annotations, 'object')!r}, semantic {parameter.semantic}"),
        )
    if semantic == "DIRECTION":  # 3ds Max's light direction
        return Role("light_direction"), "semantic", f"by semantic {parameter.semantic}"
    by_name = role_of(parameter.name)
    if str(annotation(annotations, "uiwidget") or "").lower() in ("color", "colour"):
        colour = by_name if by_name is not None and by_name.kind in _COLOUR_KINDS else Role("color")
        return colour, "annotation", "UIWidget Color"
    if semantic:  # SAS material semantics (DIFFUSE, SPECULARPOWER), COLOR, CAMERAPOSITION...
        found = role_of(semantic)
        if found is not None:
            return found, "semantic", f"by semantic {parameter.semantic}"
    if by_name is not None:
        return by_name, "name", "by name"
    ui_name = annotation(annotations, "uiname")
    by_ui_name = role_of(ui_name) if isinstance(ui_name, str) else None
    if by_ui_name is not None:
        return by_ui_name, "annotation", f"UIName {ui_name!r}"
    return None


_LIGHT_SEMANTICS = {
    "POSITION": "light_position",
    "DIRECTION": "light_direction",
    "DIFFUSE": "light_color",
    "COLOR": "light_color",
    "SPECULAR": "specular_color",
    "AMBIENT": "ambient",
}
_COLOUR_KINDS = ("light_color", "specular_color", "ambient", "diffuse_color", "color")


def _light_object(annotations: Mapping[str, Any]) -> int | None:
    """The light number a SAS `Object` annotation names ("PointLight0": 0), if it names one."""
    value = annotation(annotations, "object")
    if not isinstance(value, str):
        return None
    ws = words(value)
    if not any(w in ("light", "lamp", "sun") for w in ws):
        return None
    digits = [int(w) for w in ws if w.isdigit()]
    return digits[0] if digits else 0


def _value(
    scene: Scene, effect: Effect, parameter: Any, sense: Mapping[str, str], palette: Iterator[Any]
) -> tuple[F64, Binding] | None:
    """The rig's value for an unset numeric parameter and its binding, or None. An array of
    lights (`float3 LightPositions[4]`) gets the key light in element 0, the others zero."""
    t = parameter.type
    count = t.length if isinstance(t, Array) else None
    t = t.element if isinstance(t, Array) else t
    if not isinstance(t, Scalar | Vector) or t.kind not in (Kind.FLOAT, Kind.HALF, Kind.INT):
        return None
    found = _role(parameter) if t.kind is not Kind.INT else None  # roles are float values
    if found is not None and (count is None or found[0].kind in _LIGHT_KINDS):
        role, by, why = found
        guessed = _role_value(role, t, scene, sense.get(parameter.name), palette)
        if guessed is not None:
            value, guess, detail = guessed
            value, clamped = _clamped(parameter, value)
            reason = why + detail + (f"; {clamped}" if clamped else "")
            if count is not None:
                value = np.concatenate([value[None], np.zeros((count - 1, *value.shape))])
                reason += f"; element 0, the other {count - 1} stay zero"
            return value, _binding(parameter.name, guess, by, reason)
    if count is not None and not isinstance(t, Vector) and names_filter_weights(parameter.name):
        # A blur's taps the host fills per draw: equal weights keep the texture as it is
        # (whatever the offsets), where zero weights would draw black.
        value = np.full(count, 1.0 / count)
        guess = f"equal weights 1/{count} (a box filter)"
        return value, _binding(parameter.name, guess, "name", "by name: a filter's weights")
    middle = _range_middle(parameter, t) if count is None else None
    if middle is None:
        return None
    value, how = middle
    return value, _binding(parameter.name, _show(value), "annotation", how)


_LIGHT_KINDS = ("light_direction", "light_position", "light_range", "light_color")


def _role_value(
    role: Role, t: Any, scene: Scene, sense: str | None, palette: Iterator[Any]
) -> tuple[F64, str, str] | None:
    """(value, guess, detail for the note) of `role` in type `t`, or None where the role
    does not fit the type (a float LightDirection) or names a second light."""
    size = t.size if isinstance(t, Vector) else 1
    kind = role.kind
    if kind.startswith("light") and role.index != 0:
        return None  # one key light: the others stay dark
    if kind in ("light_direction", "light_position", "eye_position") and size not in (3, 4):
        return None
    if kind == "light_direction":
        return _light_direction(role, size, scene, sense)
    if kind == "light_position":
        where = np.asarray(KEY_LIGHT_POSITION)
        if role.space == "view":
            where = _to_view(where, scene.camera, 1.0)
        space = " (in view space)" if role.space == "view" else ""
        return _vector(where, size, 1.0), "the key light at (-2, 2, 2), upper left front", space
    if kind == "eye_position":
        if scene.camera is None:
            return None
        eye = scene.camera.position
        return _vector(np.asarray(eye), size, 1.0), f"the camera at {_point(eye)}", ""
    if kind == "viewport_size":
        return _viewport(role, size, scene.size)
    return _scalar_role(kind, size, palette)


def _light_direction(
    role: Role, size: int, scene: Scene, sense: str | None
) -> tuple[F64, str, str]:
    toward = np.asarray(KEY_TOWARD)
    if role.toward:
        chosen, detail = "toward", ", which its name says points to the light"
    elif sense is not None:
        chosen = sense
        read = "as it is" if sense == "toward" else "negated"
        detail = f"; the effect's dot products take it {read}"
    else:
        chosen = "toward"
        detail = "; its code does not show which way it points: towards the light"
    vector = toward if chosen == "toward" else -toward
    if role.space == "view":
        vector = _to_view(vector, scene.camera, 0.0)
        detail += ", in view space"
    guess = (
        "towards the key light (upper left front)"
        if chosen == "toward"
        else "the key light's direction of travel, from the upper left front"
    )
    return _vector(vector, size, 0.0), guess, detail


def _scalar_role(kind: str, size: int, palette: Iterator[Any]) -> tuple[F64, str, str] | None:
    """Colours, intensities and powers: a colour fills rgb (alpha 1), a scalar its level."""
    if kind == "specular_power":
        return (np.array(SPECULAR_POWER), "32", "") if size == 1 else None
    if kind == "light_range":
        return (np.array(LIGHT_RANGE), "a range of 25", "") if size == 1 else None
    levels = {
        "light_color": (WHITE, "white", "1"),
        "specular_color": (WHITE, "white", "1"),
        "diffuse_color": (WHITE, "white", "1"),
        "ambient": (AMBIENT, "a moderate grey (0.2)", "0.2"),
    }
    if kind in levels:
        level, colour, scalar = levels[kind]
        if size == 1:
            return np.array(level), scalar, ""
        return _vector(np.full(3, level), size, 1.0), colour, ""
    if kind == "color" and size in (3, 4):
        rgb, label = next(palette, PALETTE[0])
        return _vector(np.asarray(rgb), size, 1.0), label, ""
    return None


def _viewport(role: Role, size: int, target: tuple[int, int]) -> tuple[F64, str, str] | None:
    w, h = float(target[0]), float(target[1])
    if role.inverse:
        values = {2: [1 / w, 1 / h], 4: [1 / w, 1 / h, w, h]}
        guess = f"1 / the render size {target[0]}x{target[1]}"
    else:
        values = {2: [w, h], 4: [w, h, 1 / w, 1 / h]}
        guess = f"the render size {target[0]}x{target[1]}"
    if size not in values:
        return None
    return np.asarray(values[size]), guess, ""


def _vector(xyz: F64, size: int, w: float) -> F64:
    """xyz as a float3, or a float4 with `w` (1 for points and colours, 0 for directions)."""
    return np.asarray(xyz[:3] if size == 3 else [*xyz[:3], w], dtype=np.float64)


def _to_view(vector: F64, camera: Camera | None, w: float) -> F64:
    if camera is None:
        return vector
    return np.asarray(np.append(vector, w) @ camera.view(), dtype=np.float64)[:3]


# ---- SAS ranges -------------------------------------------------------------------------------


def _clamped(parameter: Any, value: F64) -> tuple[F64, str]:
    """`value` inside the parameter's UIMin..UIMax, and what was done if it was outside."""
    low, high = _bounds(parameter, np.shape(value))
    if low is None and high is None:
        return value, ""
    kept = np.clip(value, low if low is not None else -np.inf, high if high is not None else np.inf)
    if np.array_equal(kept, value):
        return value, ""
    return kept, "kept inside UIMin..UIMax"


def _range_middle(parameter: Any, t: Any) -> tuple[F64, str] | None:
    """The middle of UIMin..UIMax (on the UIStep grid from UIMin; a whole number for an int)."""
    shape = (t.size,) if isinstance(t, Vector) else ()
    low, high = _bounds(parameter, shape)
    if low is None or high is None:
        return None
    middle = (low + high) / 2.0
    step = _numbers(annotation(parameter.annotations, "uistep"), shape)
    how = "the middle of UIMin..UIMax"
    if step is not None and np.all(step > 0):
        middle = low + np.round((middle - low) / step) * step
        how += ", on the UIStep grid"
    if t.kind is Kind.INT:
        middle = np.round(middle)
    return np.asarray(np.clip(middle, low, high), dtype=np.float64), how


def _bounds(parameter: Any, shape: tuple[int, ...]) -> tuple[F64 | None, F64 | None]:
    annotations = parameter.annotations
    low = _numbers(annotation(annotations, "uimin"), shape)
    high = _numbers(annotation(annotations, "uimax"), shape)
    if low is not None and high is not None and np.any(low > high):
        return None, None  # a range the other way round says nothing
    return low, high


def _numbers(value: Any, shape: tuple[int, ...]) -> F64 | None:
    """An annotation's number(s) in a parameter's shape (a scalar bound applies to every
    component), or None."""
    if isinstance(value, bool) or not isinstance(value, int | float | tuple):
        return None
    try:
        array = np.asarray(value, dtype=np.float64)
        return (
            np.broadcast_to(array, shape).copy()
            if array.size != np.prod(shape)
            else array.reshape(shape)
        )
    except ValueError:
        return None


def _show(value: F64) -> str:
    numbers = np.atleast_1d(value)
    text = ", ".join(f"{v:g}" for v in numbers)
    return text if numbers.size == 1 else f"({text})"


def _point(xyz: Any) -> str:
    return "(" + ", ".join(f"{float(v):g}" for v in xyz) + ")"


# ---- textures ---------------------------------------------------------------------------------


def _texture_binding(
    scene: Scene, effect: Effect, parameter: Any, dimension: str, samplers: list[str]
) -> list[Binding]:
    """Give an unset texture (or register-bound sampler) the first of: its ResourceName file,
    its texture shader's texels, the placeholder for its role."""
    if parameter.value is not None or not isinstance(parameter.type, Texture | Sampler):
        return []
    name = parameter.name
    annotations = parameter.annotations
    why = ""
    resource = resource_name(annotations)
    if resource is not None:
        found, note = resource_file(resource, scene.effect.parent)
        if found is not None:
            try:
                parameter.set_value(
                    load_resource(found, dimension, scene.processor.texture_options())
                )
            except FxError as exc:
                why = f"ResourceName '{resource}' cannot be read: {_message(exc)}"
            else:
                shown = found.relative_to(scene.effect.parent).as_posix()
                reason = "ResourceName" + (f" '{resource}': {note}" if note else "")
                return [_binding(name, f"{shown} beside the effect", "resource", reason)]
        else:
            why = f"ResourceName '{resource}': {note}"
    function = shader_function(annotations)
    if function is not None:
        size, said = shader_size(annotations, dimension)
        try:
            uniforms = {
                p.name: p.value
                for p in effect.parameters
                if not isinstance(p.type, Texture | Sampler)
            }
            data = fill_texture_shader(effect.model.typed, function, dimension, size, uniforms)
            parameter.set_value(data)
        except FxError as exc:
            why = f"texture function {function!r} cannot be evaluated: {_message(exc)}"
        else:
            shown = "x".join(map(str, size if dimension != "CUBE" else (size[0], size[0])))
            cube = " per cube face" if dimension == "CUBE" else ""
            guess = f"{function}() evaluated over {shown} texels{cube}"
            return [_binding(name, guess, "texture shader", f"string function{said}")]
    role, source = _texture_role(parameter, samplers)
    data, guess = placeholder(role, dimension)
    parameter.set_value(data)
    reason = f"by name: {role}" if role and source == parameter.name else ""
    if role and source != parameter.name:
        reason = f"by the name of {source}: {role}"
    if dimension == "CUBE":
        reason = "a cube sampler reads it"
    if not reason:
        reason = "its name says nothing of what it holds"
    if why:
        reason = f"{why}; {reason}"
    return [_binding(name, guess, "placeholder", reason)]


def _texture_role(parameter: Any, samplers: list[str]) -> tuple[str | None, str]:
    """The texture's role by its name, then its samplers' names, then its UIName."""
    names = [parameter.name, *samplers]
    ui_name = annotation(parameter.annotations, "uiname")
    if isinstance(ui_name, str):
        names.append(ui_name)
    for name in names:
        role = texture_role_of(name)
        if role is not None:
            return role, name
    return None, parameter.name


def _message(exc: FxError) -> str:
    return exc.diagnostics[0].message if exc.diagnostics else str(exc)
