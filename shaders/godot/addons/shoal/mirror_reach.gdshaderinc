// How mirror_reach.gdshader stores a distance in an 8-bit alpha, and how water.gdshader reads it
// back: exp(−reach / scale), so near distances keep their precision (at 8 units, a step is about
// 0.04 units) and far ones fade to 0, which reads as nothing there (deep water).
#define SHOAL_MIRROR_REACH_SCALE 8.0

float shoal_mirrorReachStored(float reach) {
  return exp(-max(reach, 0.0) / SHOAL_MIRROR_REACH_SCALE);
}

// < 0: nothing stored there
float shoal_mirrorReachRead(float stored) {
  return stored < 0.5 / 255.0 ? -1.0 : -SHOAL_MIRROR_REACH_SCALE * log(stored);
}
