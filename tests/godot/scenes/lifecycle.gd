extends Node3D
## A ShoalWater and a ShoalTerrain under a camera that moves every frame, for --frames=N frames
## (default 1000): a water property and then the terrain's seed changed at run time change the
## frame (frames 20, 24 and 32 handed over); the draw calls with the water in view and with the
## camera turned to the sky (the mirror then draws nothing) are printed; and
## the engine's object, resource, node and video-memory counters are printed at frame 100 and at
## the end, so the test can see that nothing grows. It names the nodes by class_name, as a
## user's script does.

const HandOver := preload("res://hand_over.gd")


var camera: Camera3D
var water: MeshInstance3D
var terrain: MeshInstance3D
var frames := 1000
var frame := 0
var clip_in_view := []
var series := []  # the counters every 100 frames
var counters := {}
# the camera stands still while the terrain is reseeded, so only the seed changes the frame
var camera_hold := false


func _ready() -> void:
	for argument in OS.get_cmdline_user_args():
		if argument.begins_with("--frames="):
			frames = int(argument.get_slice("=", 1))
	get_viewport().msaa_3d = Viewport.MSAA_DISABLED
	camera = Camera3D.new()
	add_child(camera)
	camera.make_current()
	var sun := DirectionalLight3D.new()
	add_child(sun)
	sun.look_at_from_position(Vector3.ZERO, Vector3(-0.45, -0.55, 0.7), Vector3.UP)
	var hill := MeshInstance3D.new()
	hill.mesh = SphereMesh.new()
	add_child(hill)
	hill.global_position = Vector3(3.0, 0.5, -6.0)
	var post := MeshInstance3D.new()
	post.mesh = BoxMesh.new()
	post.scale = Vector3(1.0, 4.0, 1.0)
	add_child(post)
	post.global_position = Vector3(0.0, 2.0, 45.0)
	terrain = ShoalTerrain.new()
	terrain.size = 40.0
	terrain.segments = 64
	terrain.noise_strength = 1.2
	add_child(terrain)
	water = ShoalWater.new()
	add_child(water)


func _process(_delta: float) -> void:
	frame += 1
	if not camera_hold:
		var angle := 0.01 * frame
		camera.look_at_from_position(Vector3(12.0 * sin(angle), 4.0 + sin(3.0 * angle), 12.0 * cos(angle)), Vector3.ZERO, Vector3.UP)
	if frame == 18:
		camera_hold = true  # the frames compared below differ by the properties alone
	if frame == 20:
		_capture("before.png")
		water.water_color = Color(0.8, 0.1, 0.1)
		water.water_opacity = 0.9
	if frame == 24:
		_capture("after.png")
		terrain.seed = 9.0
	if frame == 32:
		_capture("reseeded.png")
	if frame == 38:
		counters["drawsInView"] = _draws()
		var plane: Vector4 = terrain.terrain_material.get_shader_parameter("mirror_clip_plane")
		clip_in_view = [plane.x, plane.y, plane.z, plane.w]
		# the whole plane out of view, behind the camera, which looks out at a post beyond its
		# edge: a running mirror would see the post too (from below the plane)
		camera.look_at_from_position(Vector3(0.0, 3.0, 30.0), Vector3(0.0, 3.0, 60.0), Vector3.UP)
	if frame == 44:
		counters["drawsOutOfView"] = _draws()
		var plane: Vector4 = terrain.terrain_material.get_shader_parameter("mirror_clip_plane")
		counters["clipPlaneOutOfView"] = [plane.x, plane.y, plane.z, plane.w]
		counters["clipPlaneInView"] = clip_in_view
		camera_hold = false
	if frame == 100:
		counters["at100"] = _counters()
	if frame % 100 == 0:
		series.append(_counters())
	if frame == frames:
		counters["atEnd"] = _counters()
		counters["series"] = series
		print("SHOAL_RESULT ", JSON.stringify(counters))
		print("SHOAL_DONE")


## [all the frame's draw calls (every viewport's), the main view's own]: the difference is the
## mirror's (a viewport that is not drawn keeps its last count, so it is not read directly).
func _draws() -> Array:
	return [Performance.get_monitor(Performance.RENDER_TOTAL_DRAW_CALLS_IN_FRAME),
		RenderingServer.viewport_get_render_info(get_viewport().get_viewport_rid(), RenderingServer.VIEWPORT_RENDER_INFO_TYPE_VISIBLE, RenderingServer.VIEWPORT_RENDER_INFO_DRAW_CALLS_IN_FRAME)]


func _counters() -> Array:
	return [Performance.get_monitor(Performance.OBJECT_COUNT), Performance.get_monitor(Performance.OBJECT_RESOURCE_COUNT),
		Performance.get_monitor(Performance.OBJECT_NODE_COUNT), Performance.get_monitor(Performance.OBJECT_ORPHAN_NODE_COUNT),
		Performance.get_monitor(Performance.RENDER_VIDEO_MEM_USED), Performance.get_monitor(Performance.RENDER_TEXTURE_MEM_USED)]


func _capture(name: String) -> void:
	# the frame as drawn at this point (this _process's changes show in the next frame)
	var image := get_viewport().get_texture().get_image()
	HandOver.image(name, image)
