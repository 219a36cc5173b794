## How the test scenes give the page (runGodotScene) an image: a base64 PNG through
## JavaScriptBridge and the page's shoalPut(name, text) (`outputs`), or a screenshot of the canvas
## as the page shows it (`canvases`).

static func image(name: String, picture: Image) -> void:
	JavaScriptBridge.eval("shoalPut('%s', '%s')" % [name, Marshalls.raw_to_base64(picture.save_png_to_buffer())], true)


## Asks the page for a screenshot of the canvas and waits, frame by frame, until it is taken: keep
## the scene still meanwhile, as every frame drawn until then may be the one captured.
static func canvas(name: String) -> void:
	JavaScriptBridge.eval("shoalCanvas('%s')" % name, true)
	var tree := Engine.get_main_loop() as SceneTree
	while not JavaScriptBridge.eval("shoalScene.captured.includes('%s')" % name, true):
		await tree.process_frame
