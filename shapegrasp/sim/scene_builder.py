"""Build the SAPIEN world: physics settings, a table, one object made of labelled parts and
optionally neighbour objects (clutter, entities ``clutter_<k>``).

Every collision shape of the object carries its part's index + 1 in the fourth collision
group word, so a contact can be traced back to the part it touched. Collision groups
(word 0 = what a shape is, word 1 = what it collides with) keep the arm's links out of
the table and out of each other; the hand and fingers collide with table and object. Clutter
collides like the object, and its shapes carry part tag 0 (no part of the target).
"""
from __future__ import annotations

import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from .object_spec import ObjectSpec, PartSpec

TABLE, OBJECT, ARM, HAND = 1, 2, 4, 8
ANGULAR_DAMPING = 1.0
GROUPS = {  # [is, collides-with]
    "table": [TABLE, OBJECT | HAND],
    "object": [OBJECT, TABLE | OBJECT | ARM | HAND],
    "arm": [ARM, OBJECT],
    "hand": [HAND, OBJECT | TABLE],
}


@dataclass
class World:
    """A built scene and handles to what the stages need from it."""

    scene: Any
    table: Any
    obj: Any  # the object's entity
    body: Any  # its PhysxRigidDynamicComponent
    part_names: list[str]
    render_ids: dict[int, int] = field(default_factory=dict)  # render shape id -> part index + 1
    robot: Any = None
    clutter: list[Any] = field(default_factory=list)  # the neighbours' PhysxRigidDynamicComponents
    # render shape id -> index into MATERIALS of the neighbours' surfaces (for the depth sensor)
    clutter_materials: dict[int, int] = field(default_factory=dict)


def configure_physics(timestep: float) -> None:
    """Global PhysX settings (deterministic, single-threaded CPU)."""
    import sapien

    sapien.physx.set_scene_config(enable_pcm=True, enable_tgs=True, enable_ccd=False,
                                  enable_enhanced_determinism=True, cpu_workers=0)
    sapien.physx.set_body_config(solver_position_iterations=20, solver_velocity_iterations=2,
                                 sleep_threshold=1e-4)
    sapien.physx.set_shape_config(contact_offset=0.004, rest_offset=0.0)
    sapien.physx.set_default_material(1.0, 1.0, 0.0)


_RENDERER: Any = None


def keep_renderer() -> None:
    """Hold the render device for the life of the process.

    SAPIEN frees its device (and its compiled shaders) when the last scene goes away;
    on a CPU Vulkan driver recompiling them costs seconds per scene.
    """
    import sapien

    global _RENDERER
    if _RENDERER is None:
        _RENDERER = sapien.render.SapienRenderer()


def new_scene(timestep: float, render: bool = True) -> Any:
    import sapien

    configure_physics(timestep)
    systems = [sapien.physx.PhysxCpuSystem()]
    if render:
        keep_renderer()
        systems.append(sapien.render.RenderSystem())
    scene = sapien.Scene(systems)
    scene.set_timestep(timestep)
    if render:
        scene.set_ambient_light([0.45, 0.45, 0.45])
        scene.add_directional_light([0.3, 0.2, -1.0], [0.75, 0.75, 0.75], shadow=False)
    return scene


def set_groups(entity: Any, role: str, tag: int = 0) -> None:
    """Apply a role's collision groups to every collision shape of an entity."""
    import sapien

    for comp in entity.get_components():
        if isinstance(comp, sapien.physx.PhysxRigidBaseComponent):
            for shape in comp.get_collision_shapes():
                shape.set_collision_groups([GROUPS[role][0], GROUPS[role][1], 0, tag])


def _pose(part: PartSpec) -> Any:
    import sapien

    x, y, z, w = part.rotation_xyzw
    return sapien.Pose(list(part.position), [w, x, y, z])


def _convex_file(part: PartSpec, folder: Path, index: int) -> str:
    import trimesh

    if not part.vertices or len(part.vertices) < 4:
        raise ValueError(f"convex part '{part.name}' needs at least 4 vertices")
    hull = trimesh.Trimesh(vertices=np.asarray(part.vertices, dtype=float)).convex_hull
    path = folder / f"part_{index}.obj"
    hull.export(path)
    return str(path)


def build_object(scene: Any, spec: ObjectSpec, pose: Any, render: bool = True, name: str = "object",
                 tag_parts: bool = True) -> tuple[Any, Any]:
    """One dynamic rigid body with one collision (+ visual) shape per part; with ``tag_parts``
    each shape carries its part index + 1 (else 0)."""
    import sapien

    builder = scene.create_actor_builder()
    material = sapien.physx.PhysxMaterial(spec.friction, spec.friction, 0.0)
    tmp = Path(tempfile.mkdtemp(prefix="shapegrasp_obj_"))
    for i, part in enumerate(spec.parts):
        p = _pose(part)
        colour = [*part.color, 1.0]
        kw = dict(material=material, density=part.density)
        if part.shape == "box":
            builder.add_box_collision(p, half_size=list(part.size[:3]), **kw)
            if render:
                builder.add_box_visual(p, half_size=list(part.size[:3]), material=colour, name=part.name)
        elif part.shape in ("cylinder", "capsule"):
            radius, half_length = float(part.size[0]), float(part.size[1])
            add_c = builder.add_cylinder_collision if part.shape == "cylinder" else builder.add_capsule_collision
            add_v = builder.add_cylinder_visual if part.shape == "cylinder" else builder.add_capsule_visual
            add_c(p, radius=radius, half_length=half_length, **kw)
            if render:
                add_v(p, radius=radius, half_length=half_length, material=colour, name=part.name)
        else:
            path = _convex_file(part, tmp, i)
            builder.add_convex_collision_from_file(path, p, **kw)
            if render:
                builder.add_visual_from_file(path, p, material=sapien.render.RenderMaterial(base_color=colour),
                                             name=part.name)
    builder.set_initial_pose(pose)
    obj = builder.build(name=name)
    body = obj.find_component_by_type(sapien.physx.PhysxRigidDynamicComponent)
    # PhysX has no rolling resistance: without damping a round part lying on the table rolls away
    body.set_angular_damping(ANGULAR_DAMPING)
    for i, shape in enumerate(body.get_collision_shapes()):
        g = GROUPS["object"]
        shape.set_collision_groups([g[0], g[1], 0, i + 1 if tag_parts else 0])
    return obj, body


def build_world(spec: ObjectSpec, object_pose: Any, *, timestep: float, table_half_size=(0.45, 0.45, 0.02),
                table_center_xy=(0.0, 0.0), table_top_z: float = 0.0, table_color=(0.62, 0.55, 0.45),
                render: bool = True, clutter: Sequence[tuple[ObjectSpec, Any]] = ()) -> World:
    """Table + object; the object at ``object_pose`` (a sapien.Pose); ``clutter``: neighbour
    objects, (spec, sapien.Pose) each."""
    import sapien

    scene = new_scene(timestep, render=render)
    hs = list(table_half_size)
    b = scene.create_actor_builder()
    b.add_box_collision(half_size=hs)
    if render:
        b.add_box_visual(half_size=hs, material=[*table_color, 1.0])
    b.set_initial_pose(sapien.Pose([table_center_xy[0], table_center_xy[1], table_top_z - hs[2]]))
    table = b.build_static(name="table")
    set_groups(table, "table")
    obj, body = build_object(scene, spec, object_pose, render=render)
    world = World(scene=scene, table=table, obj=obj, body=body, part_names=spec.part_names())
    if render:
        rb = obj.find_component_by_type(sapien.render.RenderBodyComponent)
        names = spec.part_names()
        for shape in rb.render_shapes:
            if shape.name in names:
                world.render_ids[int(shape.per_scene_id)] = names.index(shape.name) + 1
    for k, (c_spec, c_pose) in enumerate(clutter):
        entity, c_body = build_object(scene, c_spec, c_pose, render=render, name=f"clutter_{k}", tag_parts=False)
        world.clutter.append(c_body)
        if render:
            from .object_spec import MATERIALS

            material = {p.name: MATERIALS.index(p.material) for p in reversed(c_spec.parts)}
            for shape in entity.find_component_by_type(sapien.render.RenderBodyComponent).render_shapes:
                world.clutter_materials[int(shape.per_scene_id)] = material.get(shape.name, 0)
    return world


def part_of_shape(shape: Any) -> int:
    """Part index + 1 a collision shape of the object belongs to (0 if it is not the object's)."""
    return int(shape.get_collision_groups()[3])


def random_object_pose(rng: np.random.Generator, table_center_xy, table_top_z: float,
                       max_offset_m: float, drop_m: float = 0.003) -> Any:
    """A seeded random yaw in [0, 2 pi) and an x/y offset of up to ``max_offset_m``."""
    import sapien
    from scipy.spatial.transform import Rotation

    yaw = float(rng.uniform(0.0, 2 * np.pi))
    dx, dy = rng.uniform(-max_offset_m, max_offset_m, size=2)
    x, y, z, w = Rotation.from_euler("z", yaw).as_quat()
    return sapien.Pose([table_center_xy[0] + dx, table_center_xy[1] + dy, table_top_z + drop_m], [w, x, y, z])


def settle(world: World, seconds: float = 0.4) -> None:
    steps = max(1, int(round(seconds / world.scene.get_timestep())))
    for _ in range(steps):
        world.scene.step()


def pose_tuple(pose: Any) -> tuple[float, ...]:
    return tuple(float(v) for v in (*pose.p, *pose.q))


def pose_from_tuple(t) -> Any:
    import sapien

    return sapien.Pose(list(t[:3]), list(t[3:]))
