extends Node
## Runs the pack's lake with the ripples' clock held at --clock=S seconds (default 2), for
## --frames=N frames (default 30), and hands over the frame (frame.png: the viewport's image; and
## the canvas as shown, "frame"), with --absorption=R,G,B (per metre; default none) on the water
## and --shoreline=W (metres of water depth; default 0), --foam=F (its foam's cover), --octaves=N
## (the ripples' octaves; default 3), --caustics=S
## (the terrain's caustics under the water, strength S), --hide-water (the water still runs, unseen),
## --water-turn=DEG (about y) and --water-shift=X,Z, --split-water (the water as two coplanar
## halves side by side, split along x, each a ShoalWater with the same properties, but that the
## second's mirror leaves out layer 1 while the lake's other nodes are drawn on layer 2 as well:
## both mirrors draw the same scene, whose lowest layers differ)
## and, with --view=underwater, the camera where three.js's underwater view puts it; with
## --camera=PX,PY,PZ,TX,TY,TZ, at P looking at T (up +Y). --water-priority=N sets the water
## material's render_priority once the water is drawing (at frame 5), and SHOAL_PRIORITIES W U
## prints its own and its underwater view's at the end.
## Then Godot's output transfer through the same viewport and
## environment: a screen-filling unshaded quad whose ALBEDO is a grey ramp, level
## floor((x + ½)·256 / width) / 255 in column x (ramp.png and canvas "ramp").
## Prints SHOAL_DONE.

const HandOver := preload("res://hand_over.gd")
const RAMP := """
shader_type spatial;
render_mode unshaded, depth_test_disabled;
void fragment() { ALBEDO = vec3(floor(FRAGCOORD.x * 256.0 / VIEWPORT_SIZE.x) / 255.0); }
"""

var frames := 30
var clock := 2.0
var frame := 0
var water_priority = null
var split_water := false


func _ready() -> void:
	for argument in OS.get_cmdline_user_args():
		if argument.begins_with("--frames="):
			frames = int(argument.get_slice("=", 1))
		elif argument.begins_with("--clock="):
			clock = float(argument.get_slice("=", 1))
		elif argument == "--view=underwater":
			# three's createLakeScene({ view: 'underwater' }): in the lake, looking up
			$Lake/Camera3D.look_at_from_position(Vector3(-8.0, -2.0, 8.0), Vector3(2.0, 6.0, -2.0), Vector3.UP)
		elif argument.begins_with("--camera="):
			var at := argument.get_slice("=", 1).split(",")
			$Lake/Camera3D.look_at_from_position(Vector3(float(at[0]), float(at[1]), float(at[2])), Vector3(float(at[3]), float(at[4]), float(at[5])), Vector3.UP)
		elif argument.begins_with("--shoreline="):
			$Lake/Water.shoreline_width = float(argument.get_slice("=", 1))
		elif argument.begins_with("--octaves="):
			$Lake/Water.octaves = int(argument.get_slice("=", 1))
		elif argument.begins_with("--foam="):
			$Lake/Water.shore_foam = float(argument.get_slice("=", 1))
		elif argument.begins_with("--caustics="):
			$Lake/Terrain.caustics_water = $Lake/Water
			$Lake/Terrain.caustics_strength = float(argument.get_slice("=", 1))
		elif argument.begins_with("--water-turn="):
			$Lake/Water.rotation_degrees.y = float(argument.get_slice("=", 1))
		elif argument.begins_with("--water-shift="):
			var shift := argument.get_slice("=", 1).split(",")
			$Lake/Water.position += Vector3(float(shift[0]), 0.0, float(shift[1]))
		elif argument.begins_with("--water-priority="):
			water_priority = int(argument.get_slice("=", 1))
		elif argument == "--hide-water":
			$Lake/Water.visible = false
		elif argument == "--split-water":
			split_water = true
		elif argument.begins_with("--absorption="):
			var sigma := argument.get_slice("=", 1).split(",")
			$Lake/Water.absorption = Vector3(float(sigma[0]), float(sigma[1]), float(sigma[2]))
	if split_water:
		_split_water()
	for water in [$Lake/Water, get_node_or_null("Lake/WaterTwin")]:
		if water != null:
			water.clock = clock
			water.clock_paused = true


## The water's square as two halves along its x, the second a new ShoalWater with the first's
## exported properties: together they cover what the one did.
func _split_water() -> void:
	var water: ShoalWater = $Lake/Water
	var twin := ShoalWater.new()
	for property in water.get_property_list():
		if property.usage & PROPERTY_USAGE_SCRIPT_VARIABLE and property.usage & PROPERTY_USAGE_STORAGE:
			twin.set(property.name, water.get(property.name))
	twin.name = "WaterTwin"
	for node in $Lake.find_children("*", "VisualInstance3D", true, false):
		if not (node is ShoalWater):
			node.layers |= 2
	twin.reflection_layers = water.reflection_layers & ~1
	var half := Vector2(water.size.x * 0.5, water.size.y)
	var along := water.global_basis.x.normalized() * half.x * 0.5
	water.size = half
	twin.size = half
	twin.transform = water.transform
	water.global_position -= along
	$Lake.add_child(twin)
	twin.global_position += along


func _process(_delta: float) -> void:
	frame += 1
	if frame == 5 and water_priority != null:
		$Lake/Water.material_override.render_priority = water_priority
	if frame == frames:
		_finish()


func _finish() -> void:
	await RenderingServer.frame_post_draw
	HandOver.image("frame.png", get_viewport().get_texture().get_image())
	await HandOver.canvas("frame")
	var ramp := MeshInstance3D.new()
	var quad := QuadMesh.new()
	quad.size = Vector2(8.0, 8.0)
	ramp.mesh = quad
	var material := ShaderMaterial.new()
	material.shader = Shader.new()
	material.shader.code = RAMP
	ramp.material_override = material
	$Lake/Camera3D.add_child(ramp)
	ramp.position = Vector3(0.0, 0.0, -1.0)
	for i in 3:
		await RenderingServer.frame_post_draw
	HandOver.image("ramp.png", get_viewport().get_texture().get_image())
	await HandOver.canvas("ramp")
	for child in $Lake/Water.get_children(true):
		if child.name == "ShoalUnderwater":
			print("SHOAL_PRIORITIES %d %d" % [$Lake/Water.material_override.render_priority, child.material_override.render_priority])
	print("SHOAL_DONE")
