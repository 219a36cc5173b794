## How the test scenes give the page (runGodotScene's `outputs`) an image: a base64 PNG through
## JavaScriptBridge and the page's shoalPut(name, text).

static func image(name: String, picture: Image) -> void:
	JavaScriptBridge.eval("shoalPut('%s', '%s')" % [name, Marshalls.raw_to_base64(picture.save_png_to_buffer())], true)
