@tool
class_name ShoalWater
extends MeshInstance3D
## Shoal's water as a node (Novén 2017): a plane of two triangles shaded by water.gdshader, with
## the paper's planar reflection — a camera mirrored in the plane renders the scene into a
## SubViewport that shares this world, every frame, following the active camera — and the
## ripples' clock run here, modulo their period, so Godot's TIME rollover does not matter.
## Refraction is Godot's own screen and depth textures (no extra pass).
## Godot has no oblique near plane: what lies below the water is drawn into the mirror too.

const WATER_SHADER := preload("res://addons/shoal/water.gdshader")
const UNDERWATER_SHADER := preload("res://addons/shoal/underwater.gdshader")
const MIRROR_REACH_SHADER := preload("res://addons/shoal/mirror_reach.gdshader")
## The visual layer the water is drawn on; the mirror never draws it (the water would hide its own reflection).
const WATER_LAYER := 1 << 19
## Nodes in this group get the water plane each frame — through their set_mirror_clip_plane(plane)
## (ShoalTerrain has one), or as `uniform vec4 mirror_clip_plane` of their material_override — and
## discard what lies on the mirror's side of it (terrain_material.gdshaderinc shows how).
const MIRROR_CLIPPED_GROUP := &"shoal_mirror_clipped"
## Every ShoalWater that draws a mirror: coplanar ones find each other here (one mirror reach quad among them).
const WATERS_GROUP := &"shoal_waters"

@export var size := Vector2(40.0, 40.0):
	set(value):
		if value.x <= 0.0 or value.y <= 0.0:
			push_error("ShoalWater.size must be > 0 on both axes, got %s" % value)
			return
		size = value
		_build_mesh()

@export_group("Ripples")
@export_range(0.01, 4.0, 0.01) var ripple_scale := {{rippleScale}}:
	set(value):
		if not (value > 0.0):
			push_error("ShoalWater.ripple_scale must be > 0, got %s" % value)
			return
		ripple_scale = value
		_set_parameter("ripple_scale", value)
@export_range(0.0, 4.0, 0.01) var ripple_speed := {{rippleSpeed}}:
	set(value):
		if not is_finite(value):
			push_error("ShoalWater.ripple_speed must be a finite number, got %s" % value)
			return
		ripple_speed = value
		_set_parameter("ripple_speed", value)
@export_range(0.0, 0.1, 0.001) var ripple_strength := {{rippleStrength}}:
	set(value):
		if not (value >= 0.0 and value <= 0.5):
			push_error("ShoalWater.ripple_strength must be in [0, 0.5], got %s" % value)
			return
		ripple_strength = value
		_set_parameter("ripple_strength", value)
@export_range(0.0, 2.0, 0.01) var normal_strength := {{normalStrength}}:
	set(value):
		if not (value >= 0.0 and value <= 10.0):
			push_error("ShoalWater.normal_strength must be in [0, 10], got %s" % value)
			return
		normal_strength = value
		_set_parameter("normal_strength", value)
## Octaves of the ripples' noise, an integer in [1, 6] (three.js's octaves); the pixel's footprint
## still fades those it cannot resolve. ShoalTerrain's caustics follow it.
@export_range(1, 6, 1) var octaves := {{octaves}}:
	set(value):
		if not (value >= 1 and value <= 6):
			push_error("ShoalWater.octaves must be an integer in [1, 6], got %s" % value)
			return
		octaves = value
		_set_parameter("ripple_octaves", value)

@export_group("Optics")
@export var fresnel_exact := {{fresnelExact}}:
	set(value):
		fresnel_exact = value
		_set_parameter("fresnel_exact", value)
@export_range(1.0, 2.5, 0.001) var ior := {{ior}}:
	set(value):
		if not (value >= 1.0 and value <= 4.0):
			push_error("ShoalWater.ior must be in [1, 4], got %s" % value)
			return
		ior = value
		_set_parameter("ior", value)
@export var water_color := {{waterColor}}:
	set(value):
		water_color = value
		_set_parameter("water_color", Vector3(value.r, value.g, value.b))
@export_range(0.0, 1.0, 0.01) var water_opacity := {{waterOpacity}}:
	set(value):
		if not (value >= 0.0 and value <= 1.0):
			push_error("ShoalWater.water_opacity must be in [0, 1], got %s" % value)
			return
		water_opacity = value
		_set_parameter("water_opacity", value)

## Beer–Lambert absorption: the extinction per metre of the light's path in water, per colour
## channel (x, y, z: red, green, blue), each in [0, 1000]; the light lost becomes water_color.
## Zero leaves water_opacity alone. The same law and path as three.js's absorption (from the
## surface to what the refraction shows; from below, from the surface to the eye), and with the
## camera under the water, what it sees directly, over its line of sight below the plane.
@export var absorption := Vector3.ZERO:
	set(value):
		if not (value.is_finite() and value.x >= 0.0 and value.y >= 0.0 and value.z >= 0.0 and value.x <= 1000.0 and value.y <= 1000.0 and value.z <= 1000.0):
			push_error("ShoalWater.absorption must be a Vector3 with each channel in [0, 1000] per metre, got %s" % value)
			return
		absorption = value
		_set_parameter("absorption", value)

## The soft shoreline: the water depth, in metres in [0, 1000], over which the water fades in from
## the shore into the bed it covers, so it meets the land without a hard line (far away over at
## least eight pixels' change of depth). 0: off, a hard line. The same fade as three.js's
## shorelineWidth; from below the line stays hard.
@export_range(0.0, 1000.0, 0.01) var shoreline_width := 0.0:
	set(value):
		if not (value >= 0.0 and value <= 1000.0):
			push_error("ShoalWater.shoreline_width must be in [0, 1000] metres, got %s" % value)
			return
		shoreline_width = value
		_set_parameter("shoreline_width", value)

## Foam along the soft shoreline, its cover at the waterline in [0, 1]: patches from the ripples'
## own noise, solid at the waterline and thinning out across the shoreline's band (none while
## shoreline_width is 0). The same foam as three.js's shoreFoam.
@export_range(0.0, 1.0, 0.01) var shore_foam := 0.0:
	set(value):
		if not (value >= 0.0 and value <= 1.0):
			push_error("ShoalWater.shore_foam must be in [0, 1], got %s" % value)
			return
		shore_foam = value
		_set_parameter("shore_foam", value)

@export_group("Sun and sky")
## Towards the sun (any length but zero): the glint's light, and the analytic sky's sun.
@export var sun_direction := {{sunDirection}}:
	set(value):
		if not (value.is_finite() and value.length() > 0.0):
			push_error("ShoalWater.sun_direction must be a finite, non-zero Vector3, got %s" % value)
			return
		sun_direction = value
		_set_parameter("sun_direction", value)
@export var sun_color := {{sunColor}}:
	set(value):
		sun_color = value
		_set_parameter("sun_color", Vector3(value.r, value.g, value.b))
@export_range(1.0, 2000.0, 1.0) var shininess := {{shininess}}:
	set(value):
		if not (value >= 1.0 and value <= 1e4):
			push_error("ShoalWater.shininess must be in [1, 10000], got %s" % value)
			return
		shininess = value
		_set_parameter("shininess", value)
@export_range(0.0, 4.0, 0.01) var specular_strength := {{specularStrength}}:
	set(value):
		if not (value >= 0.0 and value <= 100.0):
			push_error("ShoalWater.specular_strength must be in [0, 100], got %s" % value)
			return
		specular_strength = value
		_set_parameter("specular_strength", value)
## The analytic sky the water reflects where the mirror shows nothing (and in the editor).
@export var sky_horizon := {{skyHorizon}}:
	set(value):
		sky_horizon = value
		_set_parameter("sky_horizon", Vector3(value.r, value.g, value.b))
@export var sky_zenith := {{skyZenith}}:
	set(value):
		sky_zenith = value
		_set_parameter("sky_zenith", Vector3(value.r, value.g, value.b))

@export_group("Reflection")
## The mirror's resolution as a share of the view's, in (0, 1].
@export_range(0.05, 1.0, 0.05) var resolution_scale := 0.5:
	set(value):
		if value <= 0.0 or value > 1.0:
			push_error("ShoalWater.resolution_scale must be in (0, 1], got %s" % value)
			return
		resolution_scale = value
## The layers the mirror draws (and the active camera's cull mask, less the water's own layer).
@export_flags_3d_render var reflection_layers := 0xFFFFF:
	set(value):
		reflection_layers = value

@export_group("Clock")
## Holds the ripples still: the clock stops (set `clock` to move it).
@export var clock_paused := false

## The ripples' clock in seconds, modulo their period. Set it to seek — a replay, a cut scene, a
## still frame; it advances by the frame time unless clock_paused.
var clock: float:
	get:
		return _clock
	set(value):
		if not is_finite(value):
			push_error("ShoalWater.clock must be a finite number of seconds, got %s" % value)
			return
		_clock = fposmod(value, _period())
		_set_parameter("clock_seconds", _clock)

var _material: ShaderMaterial
var _viewport: SubViewport
var _mirror: Camera3D
## What the eye under the water meets directly, seen through it: a quad over the view (underwater.gdshader).
var _underwater: MeshInstance3D
## Under an absorbing water, how far what the mirror shows lies from the surface, into its alpha: a quad over the mirror's view (mirror_reach.gdshader).
var _mirror_reach: MeshInstance3D
var _clock := 0.0


func _init() -> void:
	_material = ShaderMaterial.new()
	_material.shader = WATER_SHADER
	material_override = _material
	layers = WATER_LAYER
	# after the scripts that move cameras: the mirror follows this frame's camera, not the last one's
	process_priority = 1000


## The mesh and material are built from the exported properties: saving them would bring back a
## stale material on load (and the clock with it) that the node no longer drives.
func _validate_property(property: Dictionary) -> void:
	if property.name in ["material_override", "mesh"]:
		property.usage &= ~PROPERTY_USAGE_STORAGE


## The SubViewport the mirror renders (null in the editor): for its texture or its render info.
func reflection_viewport() -> SubViewport:
	return _viewport


func _ready() -> void:
	_build_mesh()
	for property in ["ripple_scale", "ripple_speed", "ripple_strength", "normal_strength", "fresnel_exact", "ior", "water_opacity",
			"absorption", "shoreline_width", "shore_foam", "sun_direction", "shininess", "specular_strength"]:
		_set_parameter(property, get(property))
	_set_parameter("ripple_octaves", octaves)
	for property in ["water_color", "sun_color", "sky_horizon", "sky_zenith"]:
		var c: Color = get(property)
		_set_parameter(property, Vector3(c.r, c.g, c.b))
	if Engine.is_editor_hint():
		return  # in the editor the analytic sky is reflected: no mirror follows the editor's camera
	_viewport = SubViewport.new()
	_viewport.name = "ShoalReflection"
	_viewport.own_world_3d = false
	_viewport.render_target_update_mode = SubViewport.UPDATE_ALWAYS
	_mirror = Camera3D.new()
	_viewport.add_child(_mirror)
	add_child(_viewport, false, Node.INTERNAL_MODE_BACK)
	_build_mesh()
	_material.set_shader_parameter("reflection_texture", _viewport.get_texture())
	_material.set_shader_parameter("reflection_projected", true)
	_material.set_shader_parameter("use_reflection_texture", true)
	_underwater = _make_underwater()
	add_child(_underwater, false, Node.INTERNAL_MODE_BACK)
	_mirror_reach = _make_mirror_reach()
	add_child(_mirror_reach, false, Node.INTERNAL_MODE_BACK)
	add_to_group(WATERS_GROUP)


## The underwater view's quad: clip space's whole square (its vertex shader ignores the camera),
## never culled, drawn before the water (both read the screen texture: the transparent pass, in
## render_priority order), on the water's layers (the mirror never draws it), hidden until needed.
func _make_underwater() -> MeshInstance3D:
	return _make_screen_quad("ShoalUnderwater", UNDERWATER_SHADER, _material.render_priority - 1)


## The mirror reach's quad: clip space's whole square for the mirror's camera only (its vertex
## shader hides it from any other), never culled, drawn last in the mirror's transparent pass,
## hidden until needed.
func _make_mirror_reach() -> MeshInstance3D:
	return _make_screen_quad("ShoalMirrorReach", MIRROR_REACH_SHADER, Material.RENDER_PRIORITY_MAX)


## A quad of side 2 whose shader places it over the whole view: never culled, casting no shadow,
## hidden until needed.
func _make_screen_quad(node_name: String, shader: Shader, priority: int) -> MeshInstance3D:
	var quad := QuadMesh.new()
	quad.size = Vector2(2.0, 2.0)
	var material := ShaderMaterial.new()
	material.shader = shader
	material.render_priority = priority
	var node := MeshInstance3D.new()
	node.name = node_name
	node.mesh = quad
	node.material_override = material
	node.cast_shadow = GeometryInstance3D.SHADOW_CASTING_SETTING_OFF
	node.custom_aabb = AABB(Vector3(-1e6, -1e6, -1e6), Vector3(2e6, 2e6, 2e6))
	node.visible = false
	return node


func _process(delta: float) -> void:
	# the ripples' clock, modulo their period, so it never loses float32 resolution and the
	# project's TIME rollover does not matter
	clock = _clock + (0.0 if clock_paused else delta)
	if _viewport == null:
		return
	var camera := get_viewport().get_camera_3d()
	# (under the water the plane may be out of view while the bed is not)
	_follow_underwater(camera)
	# no reflection is drawn while the whole plane is out of view
	var visible_now := camera != null and is_visible_in_tree() and _in_view(camera)
	_viewport.render_target_update_mode = SubViewport.UPDATE_ALWAYS if visible_now else SubViewport.UPDATE_DISABLED
	if not visible_now:
		# no mirror renders: a plane left set would cut the clipped materials in the main view
		# wherever the camera goes below it
		_set_clip_plane(Vector4.ZERO)
		_follow_mirror_reach(null)
		return
	_follow(camera)
	_follow_mirror_reach(camera)


## Mirrors the camera in the water's plane and copies what it sees with.
func _follow(camera: Camera3D) -> void:
	# the plane's normal as water.gdshader forms it (z × x, the side local +y maps to), so a sheared
	# or mirrored transform puts both on the same plane
	var normal := plane_frame().y
	var point := global_position
	var eye := camera.global_position
	var forward := -camera.global_basis.z
	var up := camera.global_basis.y
	var mirrored_eye := _mirrored_eye(camera)
	var mirrored_forward := forward - 2.0 * normal.dot(forward) * normal
	# the camera's own up, mirrored: the mirror keeps its roll, and straight-down views stay square
	var mirrored_up := up - 2.0 * normal.dot(up) * normal
	_mirror.look_at_from_position(mirrored_eye, mirrored_eye + mirrored_forward, mirrored_up)
	_mirror.projection = camera.projection
	_mirror.fov = camera.fov
	_mirror.size = camera.size
	_mirror.keep_aspect = camera.keep_aspect
	_mirror.near = camera.near
	_mirror.far = camera.far
	_mirror.environment = camera.environment
	_mirror.attributes = camera.attributes
	_mirror.cull_mask = _mirror_mask(camera)
	# the view's rendered size (under content scaling its visible rect is the base size, not this)
	var view_size := Vector2(get_viewport().get_texture().get_size())
	_viewport.size = Vector2i(maxi(1, int(view_size.x * resolution_scale)), maxi(1, int(view_size.y * resolution_scale)))
	# what lies below the water is cut from the mirror's view (no oblique near plane in Godot): the
	# plane, facing the active camera, for the materials that discard on the mirror's side of it
	var facing_camera := normal if normal.dot(eye - point) >= 0.0 else -normal
	_set_clip_plane(Vector4(facing_camera.x, facing_camera.y, facing_camera.z, -facing_camera.dot(point)))
	# world → the mirror's clip space, so the shader samples where the mirror sees each point
	var view_projection := _mirror.get_camera_projection() * Projection(_mirror.global_transform.affine_inverse())
	_material.set_shader_parameter("reflection_view_projection", view_projection)


## With the camera in the water (below its plane, within its square: a water elsewhere, above a
## camera beside it, is not the one it looks through) and absorption set, the underwater view is
## drawn, with the water's absorption, colour and plane (the water below: dot(normal, p) + offset < 0).
func _follow_underwater(camera: Camera3D) -> void:
	var normal := plane_frame().y
	var point := global_position
	var under := camera != null and is_visible_in_tree() and absorption != Vector3.ZERO and normal.dot(camera.global_position - point) < 0.0
	if under:
		var local := global_transform.affine_inverse() * camera.global_position
		under = absf(local.x) <= size.x * 0.5 and absf(local.z) <= size.y * 0.5
	_underwater.visible = under
	if not under:
		return
	_underwater.layers = layers
	var material := _underwater.material_override as ShaderMaterial
	# one below the water's, followed each frame (an app may reorder the water's transparent draw)
	material.render_priority = maxi(_material.render_priority - 1, Material.RENDER_PRIORITY_MIN)
	material.set_shader_parameter("absorption", absorption)
	material.set_shader_parameter("water_color", Vector3(water_color.r, water_color.g, water_color.b))
	material.set_shader_parameter("water_plane", Vector4(normal.x, normal.y, normal.z, -normal.dot(point)))


## What the mirror draws for this camera: never this water's own layers (the water would hide,
## and sample, its own reflection).
func _mirror_mask(camera: Camera3D) -> int:
	return reflection_layers & camera.cull_mask & ~layers & ~WATER_LAYER


## The camera's eye mirrored in this water's plane: where its mirror looks from.
func _mirrored_eye(camera: Camera3D) -> Vector3:
	var normal := plane_frame().y
	var eye := camera.global_position
	return eye - 2.0 * normal.dot(eye - global_position) * normal


## Whether this water's mirror stores its reach for this camera: it renders (the plane in view),
## the water absorbs, the eye is below the plane, and the mirror draws some layer.
func _reach_wanted(camera: Camera3D) -> bool:
	return _viewport != null and camera != null and is_visible_in_tree() and absorption != Vector3.ZERO \
			and plane_frame().y.dot(camera.global_position - global_position) < 0.0 and _mirror_mask(camera) != 0 and _in_view(camera)


## With the camera below an absorbing water's plane, the mirror stores in its alpha how far what
## it shows lies from the surface (on a layer the mirror draws), and the water reads it.
## A reach quad shows in every mirror whose eye is its own, and coplanar waters' mirrors share
## the eye: each would multiply the alpha once more. So among them one quad is drawn, the first
## water's (by instance id), on one layer of each of their mirrors.
func _follow_mirror_reach(camera: Camera3D) -> void:
	var on := _reach_wanted(camera)
	_material.set_shader_parameter("mirror_reach_stored", on)
	# the image keeps the alpha it is drawn with only when its background is transparent (the
	# background reads as nothing there: deep water, as it is); set only on a change (older 4.x
	# releases make the render target anew on every set)
	if _viewport.transparent_bg != on:
		_viewport.transparent_bg = on
	if not on:
		_mirror_reach.visible = false
		return
	var eye := _mirrored_eye(camera)
	var own_mask := _mirror_mask(camera)
	var quad_layers := own_mask & -own_mask  # one layer the mirror draws
	var first := true
	for other in get_tree().get_nodes_in_group(WATERS_GROUP):
		if other == self or not (other is ShoalWater) or other.is_queued_for_deletion() or not other._reach_wanted(camera):
			continue
		if other._mirrored_eye(camera).distance_to(eye) > 1e-4 * maxf(1.0, eye.length()):
			continue
		if other.get_instance_id() < get_instance_id():
			first = false
			break
		var mask: int = other._mirror_mask(camera)
		quad_layers |= mask & -mask
	_mirror_reach.visible = first
	if not first:
		return
	_mirror_reach.layers = quad_layers
	var normal := plane_frame().y
	var material := _mirror_reach.material_override as ShaderMaterial
	material.set_shader_parameter("water_plane", Vector4(normal.x, normal.y, normal.z, -normal.dot(global_position)))
	# (the mirror's own position: what the quad's shader compares its eye with)
	material.set_shader_parameter("mirror_eye", _mirror.global_position)


## The plane the group's materials discard beyond (Vector4.ZERO: nothing). One clipping water per
## scene: with several, the last one processed sets it for all.
func _set_clip_plane(plane: Vector4) -> void:
	for clipped in get_tree().get_nodes_in_group(MIRROR_CLIPPED_GROUP):
		if clipped.has_method("set_mirror_clip_plane"):
			clipped.set_mirror_clip_plane(plane)
		elif clipped is GeometryInstance3D and clipped.material_override is ShaderMaterial:
			clipped.material_override.set_shader_parameter("mirror_clip_plane", plane)


## Whether any of the plane lies in the camera's view this frame: outside if all four corners are
## outside one of the frustum's planes (conservative: a plane that only grazes a corner counts).
func _in_view(camera: Camera3D) -> bool:
	var corners: Array[Vector3] = []
	for corner in [Vector2(-0.5, -0.5), Vector2(0.5, -0.5), Vector2(-0.5, 0.5), Vector2(0.5, 0.5)]:
		corners.append(global_transform * Vector3(corner.x * size.x, 0.0, corner.y * size.y))
	for plane in camera.get_frustum():
		var outside := true
		for corner in corners:
			if not plane.is_point_over(corner):
				outside = false
				break
		if outside:
			return false
	return true


## The plane's world frame as water.gdshader forms it: x along local x, y the normal (z × x, the
## side local +y maps to, also under a mirroring transform), z = x × y. For shaders that follow the
## ripples (ShoalTerrain's caustics).
func plane_frame() -> Basis:
	var basis := global_basis
	var along_x := basis.x.normalized()
	var normal := signf(basis.determinant()) * basis.z.cross(basis.x).normalized()
	return Basis(along_x, normal, along_x.cross(normal))


## The ripples' period in seconds: the clock runs modulo it (see _period).
func ripple_period() -> float:
	return _period()


## The ripples' period: the shader's loop, ripple_cycles_per_hour a TIME rollover (a parameter
## left at its default reads as null: the shader's default then).
func _period() -> float:
	if _material == null:
		return 3600.0
	var cycles: Variant = _material.get_shader_parameter("ripple_cycles_per_hour")
	var rollover: Variant = _material.get_shader_parameter("time_rollover")
	return float(rollover if rollover != null else 3600.0) / float(cycles if cycles != null and int(cycles) >= 1 else 1)


func _build_mesh() -> void:
	var plane := mesh as PlaneMesh
	if plane == null:
		plane = PlaneMesh.new()
		mesh = plane
	plane.size = size


func _set_parameter(parameter: String, value: Variant) -> void:
	if _material:
		_material.set_shader_parameter(parameter, value)
