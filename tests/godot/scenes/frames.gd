extends Node
## Lets the scene below run --frames=N frames (default 30), then hands the frame over as
## frame.png and prints SHOAL_DONE.

const HandOver := preload("res://hand_over.gd")

var frames := 30
var frame := 0


func _ready() -> void:
	for argument in OS.get_cmdline_user_args():
		if argument.begins_with("--frames="):
			frames = int(argument.get_slice("=", 1))


func _process(_delta: float) -> void:
	frame += 1
	if frame == frames:
		_finish()


func _finish() -> void:
	await RenderingServer.frame_post_draw
	var image := get_viewport().get_texture().get_image()
	HandOver.image("frame.png", image)
	print("SHOAL_DONE")
