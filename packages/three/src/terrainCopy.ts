import type { Object3D } from 'three';

/**
 * Object3D.copy for a terrain with a reflection stand-in (`userData.shoalReflectionProxy`, its
 * own child): three deep-copies userData through JSON, which would turn the stand-in into its
 * JSON description, so it is left out of that copy; the clone's stand-in is its own copy of the
 * source's child (a recursive copy), or none. The stand-in the target's constructor made (a
 * clone begins as a default terrain) is removed first, so it has one stand-in, the source's.
 * Returns it.
 */
export function copyKeepingProxy<T extends Object3D>(target: T, source: T, recursive: boolean | undefined, copy: () => void): T['children'][number] | null {
  const made = target.userData.shoalReflectionProxy as Object3D | undefined;
  if (made && made !== source.userData.shoalReflectionProxy) dropStandIn(target, made);
  const proxy = source.userData.shoalReflectionProxy as Object3D | null | undefined;
  delete source.userData.shoalReflectionProxy;
  const before = target.children.length;
  try {
    copy();
  } finally {
    if (proxy !== undefined) source.userData.shoalReflectionProxy = proxy;
  }
  const index = proxy ? source.children.indexOf(proxy) : -1;
  const own = index >= 0 && recursive !== false ? target.children[before + index] ?? null : null;
  if (own) target.userData.shoalReflectionProxy = own;
  // without a stand-in of its own (none, or a copy without children) the clone is drawn whole:
  // null, or a mirror would thin its grid as a user's (GridStandIns), and its heights are read per vertex
  else if (proxy !== undefined) target.userData.shoalReflectionProxy = null;
  else delete target.userData.shoalReflectionProxy;
  return own;
}

/**
 * The target's stand-in, taken off it. Not disposed: a clone's stand-in shares its grid with its
 * source's (three's clone shares geometry). The one a clone's constructor made was never drawn, so
 * holds nothing on the GPU; a terrain already drawn and then copy()'d over keeps its old
 * stand-in's GPU resources until three drops them.
 */
function dropStandIn(target: Object3D, standIn: Object3D): void {
  target.remove(standIn);
  delete target.userData.shoalReflectionProxy;
}
