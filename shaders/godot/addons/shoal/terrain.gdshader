// Shoal terrain for Godot 4 (spatial): Novén 2017, section 7 — the Gaussian valley of eq 9 with
// noise, its analytic normal, grass/mud/sand colour and Phong lighting by Godot's own lights
// (terrain_material.gdshaderinc has the body). terrain_caustics.gdshader is the same terrain with
// caustics under a ShoalWater.
shader_type spatial;

#include "res://addons/shoal/terrain_material.gdshaderinc"
