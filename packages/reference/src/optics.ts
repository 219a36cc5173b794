// Float64 references for the optics chunks, written from the equations (Novén 2017, eqs 2–6).

/** Unpolarised Fresnel reflectance; 1 past the critical angle. cosI = cos θi on the incident side. */
export function fresnelExact(cosI: number, n1: number, n2: number): number {
  const sinI = Math.sqrt(Math.max(0, 1 - cosI * cosI));
  const sinT = (n1 / n2) * sinI; // Snell
  if (sinT > 1) return 1;
  const cosT = Math.sqrt(1 - sinT * sinT);
  const rs = (n1 * cosI - n2 * cosT) / (n1 * cosI + n2 * cosT);
  const rp = (n1 * cosT - n2 * cosI) / (n1 * cosT + n2 * cosI);
  if (!Number.isFinite(rs) || !Number.isFinite(rp)) return 0; // n1 = n2 at grazing: no interface
  return (rs * rs + rp * rp) / 2;
}

/** Eqs 5–6 exactly as printed: Schlick's approximation at the incident angle. */
export function schlickNaive(cosI: number, n1: number, n2: number): number {
  const r0 = ((n1 - n2) / (n1 + n2)) ** 2;
  return r0 + (1 - r0) * (1 - cosI) ** 5;
}

/** Schlick's approximation taken at the angle in the less dense medium (reciprocity). */
export function schlickCorrected(cosI: number, n1: number, n2: number): number {
  if (n1 <= n2) return schlickNaive(cosI, n1, n2);
  const sinT = (n1 / n2) * Math.sqrt(Math.max(0, 1 - cosI * cosI));
  if (sinT > 1) return 1;
  return schlickNaive(Math.sqrt(1 - sinT * sinT), n1, n2);
}

/** Unpolarised Fresnel transmittance from the transmission amplitudes (the power that crosses). */
export function fresnelTransmittance(cosI: number, n1: number, n2: number): number {
  const sinT = (n1 / n2) * Math.sqrt(Math.max(0, 1 - cosI * cosI));
  if (sinT > 1) return 0;
  const cosT = Math.sqrt(1 - sinT * sinT);
  const ts = (2 * n1 * cosI) / (n1 * cosI + n2 * cosT);
  const tp = (2 * n1 * cosI) / (n2 * cosI + n1 * cosT);
  return ((n2 * cosT) / (n1 * cosI)) * ((ts * ts + tp * tp) / 2);
}
