extends Node3D
## The mirror law in Godot: a red marker above a ShoalWater (ripples off, a perfect mirror) is
## drawn with and without the marker; the test finds both blobs of the difference — the marker
## and its reflection — and compares them with where the camera projects the marker and its
## mirror image (Camera3D.unproject_position). Hands over the two frames and the projections.

const HandOver := preload("res://hand_over.gd")

const ShoalWater := preload("res://addons/shoal/shoal_water.gd")

var camera: Camera3D
var marker: MeshInstance3D
var water: MeshInstance3D


func _ready() -> void:
	get_viewport().msaa_3d = Viewport.MSAA_DISABLED
	var environment := Environment.new()
	environment.background_mode = Environment.BG_COLOR
	environment.background_color = Color(0.35, 0.45, 0.6)
	var world := WorldEnvironment.new()
	world.environment = environment
	add_child(world)
	camera = Camera3D.new()
	add_child(camera)
	camera.look_at_from_position(Vector3(0.0, 5.0, 14.0), Vector3(0.0, 0.0, 0.0), Vector3.UP)
	camera.fov = 60.0
	camera.make_current()
	water = ShoalWater.new()
	water.size = Vector2(60.0, 60.0)
	water.normal_strength = 0.0
	water.ripple_strength = 0.0
	water.resolution_scale = 1.0
	add_child(water)
	water.material_override.set_shader_parameter("specular_strength", 0.0)
	marker = MeshInstance3D.new()
	var sphere := SphereMesh.new()
	sphere.radius = 0.6
	sphere.height = 1.2
	marker.mesh = sphere
	var red := StandardMaterial3D.new()
	red.shading_mode = BaseMaterial3D.SHADING_MODE_UNSHADED
	red.albedo_color = Color(1.0, 0.0, 0.0)
	marker.material_override = red
	add_child(marker)
	marker.global_position = Vector3(2.0, 2.0, -3.0)
	_run()


func _run() -> void:
	var result := {}
	await _pose("", result)
	# the same, the camera rolled by 25° (the mirror keeps the camera's own up, mirrored)
	camera.look_at_from_position(Vector3(0.0, 5.0, 14.0), Vector3(0.0, 0.0, 0.0), Vector3(sin(0.44), cos(0.44), 0.0))
	await _pose("rolled-", result)
	print("SHOAL_RESULT ", JSON.stringify(result))
	print("SHOAL_DONE")


## Frames with and without the marker, and where the camera projects it and its mirror image.
func _pose(prefix: String, result: Dictionary) -> void:
	marker.visible = true
	for i in 12:
		await RenderingServer.frame_post_draw
	var with_marker := get_viewport().get_texture().get_image()
	marker.visible = false
	for i in 4:
		await RenderingServer.frame_post_draw
	var without := get_viewport().get_texture().get_image()
	var at := marker.global_position
	var mirrored := Vector3(at.x, -at.y, at.z)
	# unproject_position works in the viewport's own coordinates (the project stretches a 512×512
	# base); the image is the window's pixels
	var to_pixels := Vector2(with_marker.get_size()) / get_viewport().get_visible_rect().size
	var projected := camera.unproject_position(at) * to_pixels
	var reflected := camera.unproject_position(mirrored) * to_pixels
	HandOver.image(prefix + "with.png", with_marker)
	HandOver.image(prefix + "without.png", without)
	result[prefix + "marker"] = [projected.x, projected.y]
	result[prefix + "reflection"] = [reflected.x, reflected.y]

