// Shoal terrain for Godot 4 (spatial) with caustics: terrain.gdshader, with the directional lights
// under a ShoalWater focused by its ripples (caustics/caustics.glsl). ShoalTerrain switches to it
// while its caustics_water is set, so a terrain without caustics does not compile them.
shader_type spatial;

#define SHOAL_TERRAIN_CAUSTICS
#include "res://addons/shoal/terrain_material.gdshaderinc"
