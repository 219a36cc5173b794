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
	# a directional light shines along its −Z: away from the water's sun, in its colour
	$Sun.look_at_from_position(Vector3.ZERO, -($Water.sun_direction as Vector3).normalized(), Vector3.UP)
	$Sun.light_color = $Water.sun_color
