extends Node3D
## What lies below the water stays out of the mirror (Godot has no oblique near plane): a red box
## wholly under an opaque ShoalWater (water_opacity 1, so nothing of it is refracted), above the
## mirror camera, whose material discards on the mirror's side of mirror_clip_plane as
## terrain.gdshader does, in the group ShoalWater keeps that plane set on. Frames with the box in
## the group and out of it are handed over, and the plane a ShoalTerrain was given is printed.

const HandOver := preload("res://hand_over.gd")

const ShoalWater := preload("res://addons/shoal/shoal_water.gd")
const ShoalTerrain := preload("res://addons/shoal/shoal_terrain.gd")
const CLIPPED := """
shader_type spatial;
render_mode unshaded;
uniform vec4 mirror_clip_plane = vec4(0.0);
varying vec3 v_world;
void vertex() { v_world = (MODEL_MATRIX * vec4(VERTEX, 1.0)).xyz; }
void fragment() {
  vec3 camera_world = INV_VIEW_MATRIX[3].xyz;
  if (dot(mirror_clip_plane.xyz, camera_world) + mirror_clip_plane.w < 0.0 && dot(mirror_clip_plane.xyz, v_world) + mirror_clip_plane.w < 0.0) { discard; }
  ALBEDO = vec3(1.0, 0.0, 0.0);
}
"""

var box: MeshInstance3D
var terrain: MeshInstance3D


func _ready() -> void:
	get_viewport().msaa_3d = Viewport.MSAA_DISABLED
	var camera := Camera3D.new()
	add_child(camera)
	camera.look_at_from_position(Vector3(0.0, 3.0, 12.0), Vector3(0.0, 0.0, 0.0), Vector3.UP)
	camera.make_current()
	var water := ShoalWater.new()
	water.normal_strength = 0.0
	water.ripple_strength = 0.0
	water.water_opacity = 1.0
	water.resolution_scale = 1.0
	water.ior = 4.0
	add_child(water)
	water.material_override.set_shader_parameter("specular_strength", 0.0)
	box = MeshInstance3D.new()
	var cube := BoxMesh.new()
	cube.size = Vector3(3.0, 1.0, 3.0)
	box.mesh = cube
	var material := ShaderMaterial.new()
	var shader := Shader.new()
	shader.code = CLIPPED
	material.shader = shader
	box.material_override = material
	add_child(box)
	box.global_position = Vector3(0.0, -1.4, 2.0)
	box.add_to_group(ShoalWater.MIRROR_CLIPPED_GROUP)
	terrain = ShoalTerrain.new()
	terrain.size = 4.0
	terrain.segments = 4
	terrain.base = -5.0
	terrain.amplitude = 0.0
	add_child(terrain)
	terrain.global_position = Vector3(30.0, 0.0, 0.0)
	_run()


func _run() -> void:
	for i in 10:
		await RenderingServer.frame_post_draw
	HandOver.image("clipped.png", get_viewport().get_texture().get_image())
	print("SHOAL_RESULT ", JSON.stringify({"terrainPlane": _vector(terrain.terrain_material.get_shader_parameter("mirror_clip_plane"))}))
	box.remove_from_group(ShoalWater.MIRROR_CLIPPED_GROUP)
	box.material_override.set_shader_parameter("mirror_clip_plane", Vector4.ZERO)
	for i in 4:
		await RenderingServer.frame_post_draw
	HandOver.image("unclipped.png", get_viewport().get_texture().get_image())
	print("SHOAL_DONE")


func _vector(v: Vector4) -> Array:
	return [v.x, v.y, v.z, v.w]

