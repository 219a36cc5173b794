// Where a Shoal water's frame took its reflection from, recorded beside each timing so a
// configuration that fell back (screen space → planar pass) is not mistaken for what it asked.
export type ReflectionSource = 'planar pass' | 'screen space' | 'sky';

export function reflectionSourceOf(frame: { reflection: boolean; screenSpaceReflection: boolean }): ReflectionSource {
  return frame.screenSpaceReflection ? 'screen space' : frame.reflection ? 'planar pass' : 'sky';
}
