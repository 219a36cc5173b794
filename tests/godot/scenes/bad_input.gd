extends Node3D
## Bad values given to ShoalWater's and ShoalTerrain's properties: each is refused with an error
## naming the property and its range (push_error), and the property keeps its value. Prints the
## values after as SHOAL_RESULT, then SHOAL_DONE.

const ShoalWater := preload("res://addons/shoal/shoal_water.gd")
const ShoalTerrain := preload("res://addons/shoal/shoal_terrain.gd")


func _ready() -> void:
	var water := ShoalWater.new()
	var terrain := ShoalTerrain.new()
	add_child(water)
	add_child(terrain)
	water.clock = 3601.5  # past the period (a 3600 s rollover, one cycle): wraps to 1.5
	var wrapped := water.clock
	water.clock = 5.0
	water.size = Vector2(0.0, 10.0)
	water.ripple_scale = -1.0
	water.ripple_speed = NAN
	water.ripple_strength = 0.6
	water.normal_strength = -0.1
	water.ior = 0.5
	water.water_opacity = 1.5
	water.resolution_scale = 0.0
	water.clock = INF
	water.absorption = Vector3(0.1, -1.0, 0.0)
	water.shoreline_width = -0.5
	water.shore_foam = 1.5
	water.octaves = 7
	water.sun_direction = Vector3.ZERO
	water.shininess = 0.0
	water.specular_strength = -1.0
	terrain.size = -4.0
	terrain.segments = 0
	terrain.noise_strength = -1.0
	terrain.noise_scale = 0.0
	terrain.caustics_strength = 1.5
	var result := {
		"water": [water.size.x, water.size.y, water.ripple_scale, water.ripple_speed, water.ripple_strength, water.normal_strength,
			water.ior, water.water_opacity, water.resolution_scale, water.clock,
			water.absorption.y, water.shoreline_width, water.shore_foam, water.sun_direction.x, water.sun_direction.y, water.sun_direction.z, water.shininess, water.specular_strength, water.octaves],
		"wrapped": [wrapped],
		"terrain": [terrain.size, terrain.segments, terrain.noise_strength, terrain.noise_scale, terrain.caustics_strength],
	}
	print("SHOAL_RESULT ", JSON.stringify(result))
	print("SHOAL_DONE")
