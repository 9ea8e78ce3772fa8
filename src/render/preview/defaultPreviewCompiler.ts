/** The project's compiler as the previews use it. */
import { compile } from '../../compiler/compile';
import { compileMaterial } from '../../compiler/material';
import { mapGlslLog } from '../../compiler/mapGlslLog';
import { uniformValues } from '../../compiler/uniformValues';
import type { PreviewCompiler } from './PreviewCompiler';

/** compile, compileMaterial, uniformValues and mapGlslLog from src/compiler. */
export const defaultPreviewCompiler: PreviewCompiler = { compile, compileMaterial, uniformValues, mapGlslLog };
