// How mirror_reach.gdshader stores a distance in an 8-bit alpha, and how water.gdshader reads it
// back: scale / (scale + reach), which maps every distance into (0, 1] (0 stays "nothing there",
// the transparent background: deep water). A step of the alpha is (scale + reach)² / (255 · scale)
// units: 0.03 at the surface, 0.13 at 8 units, 1.7 at 50, 5.7 at 100; the last step reads every
// reach from about 1350 to 4070 units as 2032, and past that it reads as nothing. (An exponential, exp(−reach / scale), kept the first
// metres a little finer but fell to nothing past about 50 units, whatever the absorption: a step
// in clear water that far down.)
#define SHOAL_MIRROR_REACH_SCALE 8.0

float shoal_mirrorReachStored(float reach) {
  return SHOAL_MIRROR_REACH_SCALE / (SHOAL_MIRROR_REACH_SCALE + max(reach, 0.0));
}

// < 0: nothing stored there
float shoal_mirrorReachRead(float stored) {
  return stored < 0.5 / 255.0 ? -1.0 : SHOAL_MIRROR_REACH_SCALE * (1.0 / stored - 1.0);
}
