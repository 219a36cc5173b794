@tool
extends Node3D
## The paper's lake (Novén 2017) as three.js's createLakeScene builds it, so the two engines can be
## compared: the camera at (−58, 20, 52) looking at (0, −1, 0) with a 50° vertical field of view,
## the sun along the sky's and the water's sun_direction, in the water's sun_color; the terrain's
## ambient light is the environment's (ambient_light_color: three.js's ambientColor, 0x8797a8).
## A tool script, so the editor's camera preview and sun are placed as in the running scene.

@export var eye := Vector3(-58.0, 20.0, 52.0)
@export var target := Vector3(0.0, -1.0, 0.0)


func _ready() -> void:
	$Camera3D.look_at_from_position(eye, target, Vector3.UP)
	# the water's sun (a parameter left at its default reads as null: ask the shader for that)
	var water: ShaderMaterial = $Water.material_override
	var sun_direction: Vector3 = _parameter(water, "sun_direction")
	# a source_color default reads as a Color, a value set from a script as it was given
	var sun_color: Variant = _parameter(water, "sun_color")
	# a directional light shines along its −Z: away from the sun
	$Sun.look_at_from_position(Vector3.ZERO, -sun_direction.normalized(), Vector3.UP)
	$Sun.light_color = sun_color if sun_color is Color else Color(sun_color.x, sun_color.y, sun_color.z)


# a parameter left at its default reads as null: ask the shader for that
func _parameter(material: ShaderMaterial, name: String) -> Variant:
	var value: Variant = material.get_shader_parameter(name)
	return value if value != null else RenderingServer.shader_get_parameter_default(material.shader.get_rid(), name)
