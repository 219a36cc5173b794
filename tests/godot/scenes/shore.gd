extends Node3D
## The soft shoreline at distance in Godot, as tests/three/shoreline.test.ts has it for three.js
## (tests/helpers/shoreRamp.ts): a ramp bed y = 0.15 x rising out of flat, still water at y = 0,
## seen from 10, 40, 160 and 320 units out, with a hard line (shoreline_width 0) and a soft one
## (0.6). The bed's colour varies smoothly over its (x, z), unlit, so the only steps are the
## bed's, the fade's and the line's. Hands over each frame as "<distance>-<hard|soft>.png".

const HandOver := preload("res://hand_over.gd")

const ShoalWater := preload("res://addons/shoal/shoal_water.gd")

const SLOPE := 0.15
const DISTANCES := [10.0, 40.0, 160.0, 320.0]

var camera: Camera3D
var water: MeshInstance3D


func _ready() -> void:
	get_viewport().msaa_3d = Viewport.MSAA_DISABLED
	var environment := Environment.new()
	environment.background_mode = Environment.BG_COLOR
	environment.background_color = Color(0.56, 0.65, 0.75)
	var world := WorldEnvironment.new()
	world.environment = environment
	add_child(world)
	# tessellated, as a user's terrain is
	var plane := PlaneMesh.new()
	plane.size = Vector2(400.0, 400.0)
	plane.subdivide_width = 99
	plane.subdivide_depth = 99
	var bed := MeshInstance3D.new()
	bed.mesh = plane
	var look := ShaderMaterial.new()
	look.shader = Shader.new()
	look.shader.code = """
shader_type spatial;
render_mode unshaded;
varying vec3 world;
void vertex() { world = (MODEL_MATRIX * vec4(VERTEX, 1.0)).xyz; }
void fragment() { ALBEDO = vec3(0.35 + 0.05 * sin(0.02 * world.x), 0.28 + 0.05 * sin(0.02 * world.z), 0.18); }
"""
	bed.material_override = look
	bed.rotation.z = atan(SLOPE)
	add_child(bed)
	camera = Camera3D.new()
	camera.fov = 45.0
	camera.near = 0.1
	camera.far = 500.0
	add_child(camera)
	camera.make_current()
	water = ShoalWater.new()
	water.size = Vector2(400.0, 400.0)
	water.normal_strength = 0.0
	water.ripple_strength = 0.0
	water.specular_strength = 0.0
	water.resolution_scale = 1.0
	add_child(water)
	_run()


func _run() -> void:
	for distance in DISTANCES:
		camera.look_at_from_position(Vector3(-0.3 * distance, 0.4 * distance, distance), Vector3.ZERO, Vector3.UP)
		for look in [["hard", 0.0], ["soft", 0.6]]:
			water.shoreline_width = look[1]
			for i in 8:
				await RenderingServer.frame_post_draw
			HandOver.image("%d-%s.png" % [int(distance), look[0]], get_viewport().get_texture().get_image())
	print("SHOAL_DONE")
