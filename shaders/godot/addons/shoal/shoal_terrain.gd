@tool
class_name ShoalTerrain
extends MeshInstance3D
## Shoal's terrain (Novén 2017, section 7): a subdivided PlaneMesh displaced on the GPU by
## terrain.gdshader — the Gaussian valley of eq 9 with simplex noise on its amplitude and spreads.
## Defaults are three.js createLakeScene's terrain. height_at() is the shader's vertex height on
## the CPU (float64), for gameplay, placement and the optional HeightMapShape3D collision.
##
## The mesh and material are rebuilt from the exported properties and are not saved with the
## scene. To change the colour uniforms, call terrain_material.set_shader_parameter(); to replace
## the shading, set material_override (the displacement then comes from that material alone).

const SHADER_PATH := "res://addons/shoal/terrain.gdshader"
## The same terrain with caustics, used while caustics_water is set (a terrain without them does not compile them).
const CAUSTICS_SHADER_PATH := "res://addons/shoal/terrain_caustics.gdshader"
# the shader's offsets to the spreads' noise fields (shoal_terrainHeight's shiftX, shiftY)
const SHIFT_X := [5.31, 2.93]
const SHIFT_Y := [-3.67, 6.21]
# shoal_snoiseGrad's corrected kernel
const RADIUS2 := 0.5
const SCALE := 105.0

## Side of the square in local units.
@export_range(0.01, 10000.0, 0.01, "or_greater") var size: float = 160.0:
	set(value):
		if not (value > 0.0):
			push_error("ShoalTerrain.size must be > 0, got %s" % value)
			return
		size = value
		_update_mesh()
		_queue_collision()
## Grid cells per side (the PlaneMesh gets segments − 1 subdivisions).
@export_range(1, 2048, 1) var segments: int = 192:
	set(value):
		if value < 1 or value > 2048:
			push_error("ShoalTerrain.segments must be in [1, 2048], got %s" % value)
			return
		segments = value
		_update_mesh()
		_queue_collision()
## Picks the noise: one number changes the look.
@warning_ignore("shadowed_global_identifier") # named as the shader uniform, over @GDScript.seed()
@export_range(-1000.0, 1000.0, 1.0, "or_less", "or_greater") var seed: float = 1.0:
	set(value):
		seed = value
		_update_shape()
## Noise on the Gaussian's amplitude and spreads (0: a perfect Gaussian).
@export_range(0.0, 4.0, 0.01) var noise_strength: float = 0.45:
	set(value):
		if not (value >= 0.0):
			push_error("ShoalTerrain.noise_strength must be ≥ 0, got %s" % value)
			return
		noise_strength = value
		_update_shape()
## Noise frequency: features per unit.
@export_range(0.001, 1.0, 0.001, "or_greater") var noise_scale: float = 0.035:
	set(value):
		if not (value > 0.0):
			push_error("ShoalTerrain.noise_scale must be > 0, got %s" % value)
			return
		noise_scale = value
		_update_shape()
## The Gaussian's amplitude A; negative makes a valley.
@export_range(-50.0, 50.0, 0.1, "or_less", "or_greater") var amplitude: float = -7.0:
	set(value):
		amplitude = value
		_update_shape()
## Height far from the centre (the shader's base_height).
@export_range(-50.0, 50.0, 0.1, "or_less", "or_greater") var base: float = 2.5:
	set(value):
		base = value
		_update_shape()
## Centre (x0, z0) of the Gaussian, in local units.
@export var center: Vector2 = Vector2(0.0, 0.0):
	set(value):
		center = value
		_update_shape()
## Spreads (σx, σz); the shader clamps each to ≥ 1e-3.
@export var sigma: Vector2 = Vector2(26.0, 20.0):
	set(value):
		sigma = value
		_update_shape()
## Adds a StaticBody3D child with a HeightMapShape3D sampled from height_at at the mesh's vertices.
@export var collision: bool = false:
	set(value):
		collision = value
		_queue_collision()

@export_group("Caustics")
## The water whose ripples focus the sun's light on the bed below it (caustics), followed each
## frame: its plane, square, clock, ripples, octaves and index. null: none (even light). Godot's
## directional lights are focused. With a material_override, that material is drawn instead,
## without them.
@export var caustics_water: ShoalWater:
	set(value):
		caustics_water = value
		_use_shader()
## How much of the focused light, in [0, 1]: 0 the even light, 1 the focused light.
@export_range(0.0, 1.0, 0.01) var caustics_strength: float = 1.0:
	set(value):
		if not (value >= 0.0 and value <= 1.0):
			push_error("ShoalTerrain.caustics_strength must be in [0, 1], got %s" % value)
			return
		caustics_strength = value
		_material.set_shader_parameter("caustics_strength", value)
@export_group("")

## The terrain.gdshader material on the mesh (colour uniforms can be set on it).
var terrain_material: ShaderMaterial:
	get:
		return _material

var _plane := PlaneMesh.new()
var _material := ShaderMaterial.new()
var _body: StaticBody3D
var _collision_queued := false


func _init() -> void:
	# ShoalWater sets the water plane on the group's members, so the mirror does not draw what lies
	# below the water (Godot has no oblique near plane)
	add_to_group(&"shoal_mirror_clipped")
	_use_shader()
	_plane.material = _material
	mesh = _plane
	_update_mesh()
	_update_shape()
	# after ShoalWater (1000) has run this frame's clock
	process_priority = 1001


## The caustics' water, followed: ShoalWater's plane frame, square, clock, ripples and octaves, each frame.
func _process(_delta: float) -> void:
	if not is_instance_valid(caustics_water):
		# the water was freed: back to the even light, not a frozen pattern
		caustics_water = null
		return
	var water := caustics_water
	if not water.is_inside_tree():
		return
	_material.set_shader_parameter("caustics_world_to_water", Projection(water.global_transform.affine_inverse()))
	_material.set_shader_parameter("caustics_half_size", water.size / 2.0)
	_material.set_shader_parameter("caustics_plane_frame", water.plane_frame())
	_material.set_shader_parameter("caustics_plane_point", water.global_position)
	_material.set_shader_parameter("caustics_clock", water.clock)
	_material.set_shader_parameter("caustics_ripple_period", water.ripple_period())
	_material.set_shader_parameter("caustics_ripple_scale", water.ripple_scale)
	_material.set_shader_parameter("caustics_ripple_speed", water.ripple_speed)
	_material.set_shader_parameter("caustics_normal_strength", water.normal_strength)
	_material.set_shader_parameter("caustics_ior", water.ior)
	_material.set_shader_parameter("caustics_octaves", water.octaves)


## terrain_caustics.gdshader while there is a caustics_water, else terrain.gdshader (the shape's
## parameters set again on the new one).
func _use_shader() -> void:
	var path := CAUSTICS_SHADER_PATH if caustics_water != null else SHADER_PATH
	if _material.shader == null or _material.shader.resource_path != path:
		var first := _material.shader == null
		_material.shader = load(path)
		if not first:
			_update_shape()
	_material.set_shader_parameter("caustics_strength", caustics_strength if caustics_water != null else 0.0)
	if is_inside_tree():
		set_process(caustics_water != null)


func _ready() -> void:
	# Godot turns processing on at ready for a script with _process: only a terrain with caustics needs it
	set_process(caustics_water != null)


## The water plane (ShoalWater calls this each frame): xyz its normal towards the active camera,
## w = −normal·point; terrain.gdshader discards what lies beyond it for a camera beyond it.
func set_mirror_clip_plane(plane: Vector4) -> void:
	_material.set_shader_parameter("mirror_clip_plane", plane)
	if material_override is ShaderMaterial:
		material_override.set_shader_parameter("mirror_clip_plane", plane)


# The generated mesh (and its material) is derived state: keep it out of saved scenes.
func _validate_property(property: Dictionary) -> void:
	if property.name == "mesh":
		property.usage &= ~PROPERTY_USAGE_STORAGE


## Height of the surface at local (x, z): the shader's vertex height (shoal_terrainHeight's .x).
func height_at(x: float, z: float) -> float:
	return terrain_height(x, z, center, sigma, amplitude, base, noise_strength, noise_scale, seed)


## Height at local (x, z), so a caller can also place things with height_at(p.x, p.z).
func local_point_at(x: float, z: float) -> Vector3:
	return Vector3(x, height_at(x, z), z)


## shoal_terrainHeight's height for any parameters: base + A(p) · exp(−Q(p)) (eq 9 with noise).
static func terrain_height(x: float, z: float, center_: Vector2, sigma_: Vector2, amplitude_: float,
		base_: float, noise_strength_: float, noise_scale_: float, seed_: float) -> float:
	var qx := x * noise_scale_
	var qz := z * noise_scale_
	var n_a := simplex_noise(qx, qz, seed_)
	var n_x := simplex_noise(qx + SHIFT_X[0], qz + SHIFT_X[1], seed_)
	var n_z := simplex_noise(qx + SHIFT_Y[0], qz + SHIFT_Y[1], seed_)
	var s := noise_strength_
	var a := amplitude_ * (1.0 + s * n_a)
	# the shader's max(sigma, vec2(1e-3)), then the spreads scaled by exp(s·n) so they stay positive
	var rx := (x - center_.x) / (maxf(sigma_.x, 1e-3) * exp(s * n_x))
	var rz := (z - center_.y) / (maxf(sigma_.y, 1e-3) * exp(s * n_z))
	return base_ + a * exp(-0.5 * (rx * rx + rz * rz))


## The value of shoal_snoiseGrad (corrected kernel), in float64 with exact integer hashing —
## what the shader's floor((x + 0.5) / m) hashing computes exactly in float32 too.
static func simplex_noise(x: float, y: float, z: float) -> float:
	# skew into the cubic lattice (F3 = 1/3), unskew the cell origin back (G3 = 1/6)
	var skew := (x + y + z) / 3.0
	var i := floorf(x + skew)
	var j := floorf(y + skew)
	var k := floorf(z + skew)
	var unskew := (i + j + k) / 6.0
	var x0 := x - i + unskew
	var y0 := y - j + unskew
	var z0 := z - k + unskew
	# the simplex as the shader ranks it: ge = (x ≥ y, y ≥ z, z > x), o1 = min(ge, lt.zxy),
	# o2 = max(ge, lt.zxy) — one comparison strict, so a triple tie (integer q and seed) still
	# picks a proper simplex and the height is continuous there
	var ge_x := x0 >= y0
	var ge_y := y0 >= z0
	var ge_z := z0 > x0
	var o1x := int(ge_x and not ge_z)
	var o1y := int(ge_y and not ge_x)
	var o1z := int(ge_z and not ge_y)
	var o2x := int(ge_x or not ge_z)
	var o2y := int(ge_y or not ge_x)
	var o2z := int(ge_z or not ge_y)
	var ci := posmod(int(i), 289)
	var cj := posmod(int(j), 289)
	var ck := posmod(int(k), 289)
	var sum := _corner(_hash(ci, cj, ck, 0, 0, 0), x0, y0, z0)
	sum += _corner(_hash(ci, cj, ck, o1x, o1y, o1z), x0 - o1x + 1.0 / 6.0, y0 - o1y + 1.0 / 6.0, z0 - o1z + 1.0 / 6.0)
	sum += _corner(_hash(ci, cj, ck, o2x, o2y, o2z), x0 - o2x + 1.0 / 3.0, y0 - o2y + 1.0 / 3.0, z0 - o2z + 1.0 / 3.0)
	sum += _corner(_hash(ci, cj, ck, 1, 1, 1), x0 - 0.5, y0 - 0.5, z0 - 0.5)
	return SCALE * sum


# The permutation (34v² + v) mod 289, z first, as the shader nests it.
static func _hash(ci: int, cj: int, ck: int, a: int, b: int, c: int) -> int:
	return _permute(_permute(_permute(ck + c) + cj + b) + ci + a)


static func _permute(v: int) -> int:
	return posmod((34 * v + 1) * v, 289)


# One corner's m⁴ (g·d), g the hash's gradient on the octahedron, counted in sevenths so the fold
# test |x| + |y| = 1 is exact (as the shader's corrected path does).
static func _corner(h: int, px: float, py: float, pz: float) -> float:
	var m := RADIUS2 - (px * px + py * py + pz * pz)
	if m <= 0.0:
		return 0.0
	var n := h % 49
	var column := floori(n / 7.0)
	var ax := 2.0 * column - 6.5
	var ay := 2.0 * (n - 7 * column) - 6.5
	var az := 7.0 - absf(ax) - absf(ay)
	if az <= 0.0:
		ax -= signf(ax) * 7.0
		ay -= signf(ay) * 7.0
	var gx := ax / 7.0
	var gy := ay / 7.0
	var gz := az / 7.0
	# first-order Taylor normalisation, part of the function's definition
	var inv := 1.79284291400159 - 0.85373472095314 * (gx * gx + gy * gy + gz * gz)
	var m2 := m * m
	return m2 * m2 * inv * (gx * px + gy * py + gz * pz)


func _update_mesh() -> void:
	_plane.size = Vector2(size, size)
	_plane.subdivide_width = segments - 1
	_plane.subdivide_depth = segments - 1
	_update_bounds()


func _update_shape() -> void:
	_material.set_shader_parameter("seed", seed)
	_material.set_shader_parameter("noise_strength", noise_strength)
	_material.set_shader_parameter("noise_scale", noise_scale)
	_material.set_shader_parameter("amplitude", amplitude)
	_material.set_shader_parameter("base_height", base)
	_material.set_shader_parameter("center", center)
	_material.set_shader_parameter("sigma", sigma)
	_update_bounds()
	_queue_collision()


# The flat plane's AABB would cull a displaced terrain: cover every height the shader can give,
# base + A(1 ± s) · [0, 1] (noise in [-1, 1]).
func _update_bounds() -> void:
	var a := amplitude
	var s := noise_strength
	var low := base + minf(0.0, minf(a * (1.0 - s), a * (1.0 + s)))
	var high := base + maxf(0.0, maxf(a * (1.0 - s), a * (1.0 + s)))
	_plane.custom_aabb = AABB(Vector3(-size / 2.0, low, -size / 2.0), Vector3(size, high - low, size))


# Sampling the heightmap is (segments + 1)² height_at calls: once per frame at most, however
# many properties changed.
func _queue_collision() -> void:
	if _collision_queued:
		return
	if not collision and _body == null:
		return
	_collision_queued = true
	_rebuild_collision.call_deferred()


func _rebuild_collision() -> void:
	_collision_queued = false
	if _body != null:
		_body.free()
		_body = null
	if not collision:
		return
	var samples := segments + 1
	var cell := size / segments
	var half := size / 2.0
	var heights := PackedFloat32Array()
	heights.resize(samples * samples)
	# row-major, x fastest; the shape is scaled by `cell` below, so heights are divided by it
	for row in samples:
		var z := row * cell - half
		for column in samples:
			heights[row * samples + column] = height_at(column * cell - half, z) / cell
	var shape := HeightMapShape3D.new()
	shape.map_width = samples
	shape.map_depth = samples
	shape.map_data = heights
	var collider := CollisionShape3D.new()
	collider.shape = shape
	# HeightMapShape3D's points are 1 apart and centred: a uniform scale spaces them like the mesh
	collider.scale = Vector3.ONE * cell
	_body = StaticBody3D.new()
	_body.name = "TerrainBody"
	_body.add_child(collider)
	# internal: not listed in the scene dock and never saved with the scene
	add_child(_body, false, Node.INTERNAL_MODE_BACK)
