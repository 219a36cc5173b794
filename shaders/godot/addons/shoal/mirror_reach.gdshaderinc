// How mirror_reach.gdshader stores a distance in an 8-bit alpha, and how water.gdshader reads it
// back: exp(−reach / scale), so near distances keep their precision (at 8 units a step of the
// alpha is about 0.09 units) and far ones fade to 0: past about 50 units (8 · ln 510) it reads as
// nothing there (deep water), whatever the absorption — a step in clear water that far down.
#define SHOAL_MIRROR_REACH_SCALE 8.0

float shoal_mirrorReachStored(float reach) {
  return exp(-max(reach, 0.0) / SHOAL_MIRROR_REACH_SCALE);
}

// < 0: nothing stored there
float shoal_mirrorReachRead(float stored) {
  return stored < 0.5 / 255.0 ? -1.0 : -SHOAL_MIRROR_REACH_SCALE * log(stored);
}
