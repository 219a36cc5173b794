extends Node3D
## ShoalTerrain in the real engine: height_at at fixed points (JSON, for
## the float64 reference in Node), the HeightMapShape3D collision by raycasts, and the shader's own
## vertex heights read back from a top-down orthographic render.

const HandOver := preload("res://hand_over.gd")

# loaded by path: the runner's global class cache does not list ShoalTerrain
const TerrainScript := preload("res://addons/shoal/shoal_terrain.gd")

# the probe's height window, encoded in 3 digits of base 128 (21 bits: 1.1e-5 per step)
const PROBE_LOW := -16.0
const PROBE_RANGE := 24.0


func _ready() -> void:
	var args := OS.get_cmdline_user_args()
	get_viewport().msaa_3d = Viewport.MSAA_DISABLED
	get_viewport().screen_space_aa = Viewport.SCREEN_SPACE_AA_DISABLED
	get_viewport().use_debanding = false
	var cases: Array = JSON.parse_string(FileAccess.get_file_as_string("res://cases.json"))
	for case in cases:
		var terrain := _make(case.params)
		var started := Time.get_ticks_usec()
		var heights := []
		for p in case.points:
			heights.append(terrain.height_at(p[0], p[1]))
		var us := Time.get_ticks_usec() - started
		print("HEIGHTS ", JSON.stringify({"name": case.name, "us": us, "heights": heights}, "", false, true))
		terrain.free()
	if "--no-collision" not in args:
		await _check_collision(cases[0].params)
	if "--no-render" not in args:
		await _check_render(cases)
	print("SHOAL_DONE")


func _make(params: Dictionary) -> MeshInstance3D:
	var terrain: MeshInstance3D = TerrainScript.new()
	for key in params:
		var v = params[key]
		terrain.set(key, Vector2(v[0], v[1]) if v is Array else v)
	return terrain


func _check_collision(params: Dictionary) -> void:
	var terrain := _make(params)
	terrain.collision = true
	add_child(terrain)
	# the body is built in a deferred call; time a synchronous rebuild as well
	var started := Time.get_ticks_usec()
	terrain._rebuild_collision()
	print("collision rebuild ", (Time.get_ticks_usec() - started) / 1000.0, " ms for ", terrain.segments + 1, "² samples")
	await get_tree().process_frame
	await get_tree().physics_frame
	await get_tree().physics_frame
	var space := get_world_3d().direct_space_state
	var segments: int = terrain.segments
	var cell: float = terrain.size / segments
	var half: float = terrain.size / 2.0
	var worst_vertex := 0.0
	var worst_between := 0.0
	var hits := 0
	for n in 60:
		# vertices, and points between them (where the two triangulations may differ)
		var i := 7 + (n * 37) % (segments - 14)
		var j := 11 + (n * 53) % (segments - 22)
		for offset in [Vector2.ZERO, Vector2(0.37, 0.61)]:
			var x: float = (i + offset.x) * cell - half
			var z: float = (j + offset.y) * cell - half
			var hit := space.intersect_ray(PhysicsRayQueryParameters3D.create(Vector3(x, 60, z), Vector3(x, -60, z)))
			if hit.is_empty():
				continue
			hits += 1
			var d := absf(hit.position.y - terrain.height_at(x, z))
			if offset == Vector2.ZERO:
				worst_vertex = maxf(worst_vertex, d)
			else:
				worst_between = maxf(worst_between, d)
	print("physics engine: ", ProjectSettings.get_setting("physics/3d/physics_engine"))
	print("COLLISION ", JSON.stringify({"hits": hits, "worst_vertex": worst_vertex, "worst_between": worst_between}))
	terrain.queue_free()
	await get_tree().process_frame


# The shader's vertex() copied from terrain.gdshader's body as it is, its fragment() replaced by one
# that writes the displaced height (v_ground.y, exact at a vertex) as 3 bytes.
func _probe_shader() -> Shader:
	var source := FileAccess.get_file_as_string("res://addons/shoal/terrain_material.gdshaderinc")
	var cut := source.find("void fragment()")
	source = "shader_type spatial;\nrender_mode unshaded;\n" + source.substr(0, cut)
	source += """
uniform float shoal_probe_low = %s;
uniform float shoal_probe_range = %s;
void fragment() {
  float u = clamp((v_ground.y - shoal_probe_low) / shoal_probe_range, 0.0, 0.99999994) * 128.0;
  float b0 = floor(u);
  u = (u - b0) * 128.0;
  float b1 = floor(u);
  float b2 = floor((u - b1) * 128.0);
  ALBEDO = (vec3(b0, b1, b2) + 64.0) / 255.0;
}
""" % [PROBE_LOW, PROBE_RANGE]
	var shader := Shader.new()
	shader.code = source
	return shader


func _check_render(cases: Array) -> void:
	var terrain := _make(cases[0].params)
	add_child(terrain)
	var segments: int = terrain.segments
	var cell: float = terrain.size / segments
	var camera := Camera3D.new()
	camera.projection = Camera3D.PROJECTION_ORTHOGONAL
	# one pixel per grid cell, pixel centres on vertices (the view is 256 px, the camera offset by half a cell)
	camera.size = 256.0 * cell
	camera.near = 1.0
	camera.far = 200.0
	camera.position = Vector3(-0.5 * cell, 80.0, -0.5 * cell)
	camera.rotation = Vector3(-PI / 2.0, 0.0, 0.0)
	add_child(camera)
	camera.make_current()

	# the output transfer, measured: a screen-wide ramp of ALBEDO levels 0..255 by pixel column
	var ramp_shader := Shader.new()
	ramp_shader.code = "shader_type spatial;\nrender_mode unshaded;\nvoid fragment() { ALBEDO = vec3(floor(FRAGCOORD.x) / 255.0); }\n"
	var ramp := MeshInstance3D.new()
	ramp.mesh = PlaneMesh.new()
	ramp.mesh.size = Vector2(1000.0, 1000.0)
	ramp.material_override = ShaderMaterial.new()
	ramp.material_override.shader = ramp_shader
	add_child(ramp)
	terrain.visible = false
	var image := await _frame()
	var view := image.get_size()
	var transfer := []
	for x in 256:
		transfer.append(roundi(image.get_pixel(x, view.y / 2).r * 255.0))
	ramp.queue_free()
	terrain.visible = true
	# digits in base 128 on levels 64..191, checked to come through the transfer unchanged
	var safe := true
	for x in range(64, 192):
		safe = safe and transfer[x] == x
	print("viewport ", view, " visible rect ", get_viewport().get_visible_rect(), "; levels 64..191 pass unchanged: ", safe, "; transfer ", transfer.slice(0, 64))

	var probe := ShaderMaterial.new()
	probe.shader = _probe_shader()
	terrain.material_override = probe
	for case in cases.slice(0, 2):
		for key in case.params:
			var v = case.params[key]
			terrain.set(key, Vector2(v[0], v[1]) if v is Array else v)
		# material_override replaces the node's material: give the probe the same uniforms
		for name in ["seed", "noise_strength", "noise_scale", "amplitude", "base_height", "center", "sigma"]:
			probe.set_shader_parameter(name, terrain.terrain_material.get_shader_parameter(name))
		image = await _frame()
		HandOver.image("probe-%s.png" % case.name, image)
		var half: float = terrain.size / 2.0
		# the image is the viewport's texture; project_ray_origin takes visible-rect coordinates
		var to_rect := get_viewport().get_visible_rect().size / Vector2(view)
		var worst := 0.0
		var worst_at := Vector2()
		var snap := 0.0
		var count := 0
		var sum2 := 0.0
		for py in view.y:
			for px in view.x:
				var origin := camera.project_ray_origin(Vector2(px + 0.5, py + 0.5) * to_rect)
				var fi := (origin.x + half) / cell
				var fj := (origin.z + half) / cell
				var i := roundi(fi)
				var j := roundi(fj)
				# interior vertices only (the outer edge falls on the raster's tie-breaking)
				if i < 1 or j < 1 or i > segments - 1 or j > segments - 1:
					continue
				snap = maxf(snap, maxf(absf(fi - i), absf(fj - j)))
				var c := image.get_pixel(px, py)
				var code := (roundi(c.r * 255.0) - 64) * 16384 + (roundi(c.g * 255.0) - 64) * 128 + roundi(c.b * 255.0) - 64
				var gpu := PROBE_LOW + PROBE_RANGE * (code + 0.5) / 2097152.0
				var x := i * cell - half
				var z := j * cell - half
				var d := absf(gpu - terrain.height_at(x, z))
				sum2 += d * d
				count += 1
				if d > worst:
					worst = d
					worst_at = Vector2(i * cell - half, j * cell - half)
		print("RENDER ", JSON.stringify({"name": case.name, "vertices": count, "worst": worst, "worst_at": [worst_at.x, worst_at.y],
			"rms": sqrt(sum2 / maxf(count, 1)), "snap_cells": snap}))


func _frame() -> Image:
	await RenderingServer.frame_post_draw
	await RenderingServer.frame_post_draw
	return get_viewport().get_texture().get_image()
