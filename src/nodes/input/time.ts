import type { NodeDefinition } from '../types';

/** The animation time in seconds. */
const time: NodeDefinition = {
  type: 'input/time',
  title: 'Time',
  category: 'input',
  description: 'The animation time in seconds: a parameter of the render, so every frame is reproducible.',
  keywords: ['animation', 'seconds', 'frame', 'clock', 't'],
  shader: 'input/time',
};
export default time;
