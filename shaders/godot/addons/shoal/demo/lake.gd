extends Node3D
## The paper's lake (Novén 2017) as three.js's createLakeScene builds it, so the two engines can be
## compared: the camera at (−58, 20, 52) looking at (0, −1, 0) with a 50° vertical field of view,
## and the sun along the sky's and the water's sun_direction.

@export var eye := Vector3(-58.0, 20.0, 52.0)
@export var target := Vector3(0.0, -1.0, 0.0)


func _ready() -> void:
	$Camera3D.look_at_from_position(eye, target, Vector3.UP)
	# the water's sun (a parameter left at its default reads as null: ask the shader for that)
	var water: ShaderMaterial = $Water.material_override
	var sun_direction: Variant = water.get_shader_parameter("sun_direction")
	if sun_direction == null:
		sun_direction = RenderingServer.shader_get_parameter_default(water.shader.get_rid(), "sun_direction")
	# a directional light shines along its −Z: away from the sun
	$Sun.look_at_from_position(Vector3.ZERO, -(sun_direction as Vector3).normalized(), Vector3.UP)
