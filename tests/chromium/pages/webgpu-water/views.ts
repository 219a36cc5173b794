// Cameras the page draws with and the tests compute each pixel's ray from: one set of numbers.

/** The slanted view of the absorption's ramp bed: perspective, looking down at about 27°. */
export const ABSORPTION_VIEW = { fov: 50, near: 0.1, far: 100, position: [-13, 6, 10] as [number, number, number], target: [-13, 0, -2] as [number, number, number] };

/** The tinted water of the slanted absorption frames: its colour (sRGB hex) and constant opacity. */
export const ABSORPTION_TINT = { waterColor: 0x2a6f8f, waterOpacity: 0.2 };
/** The perspective camera's field of view from below (degrees), 3 units under the surface looking straight up: its corners' rays 40° from the vertical, inside Snell's window. */
export const BELOW_FOV = 60;
/** From below with nothing under the water, looking up 35° above the horizon (BELOW_FOV wide): its upper rows meet the surface past the critical angle. */
export const BELOW_SLANT = { elevation: 35, depth: 3 };
