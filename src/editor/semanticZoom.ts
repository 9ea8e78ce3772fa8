/**
 * Semantic zoom (the design document, 4.2.2): scale stands for granularity. Far away a node
 * is a coloured card with its label and preview; closer, its ports, types and widgets fade
 * in; closer still its GLSL code becomes readable and then editable. Every level is an
 * opacity that changes continuously with the zoom, so nothing pops.
 */
import { smoothstep } from './geometry';

/** Below this screen size (px) text is not drawn at all: it could not be read (text fades in above it, quickly: faint grey text at 9 px reads as a smudge). */
export const MIN_TEXT_PX = 8;
/** The font size of widget text (world units): a widget is drawn only as far out as its label can be read. */
export const WIDGET_FONT = 9.5;
/** Code is drawn as text from this screen size (px); below it the code box shows a placeholder. */
export const CODE_TEXT_PX = 9;
/** Code becomes editable in place (CodeMirror) once its font is at least this big on screen (its canvas text has faded in fully). */
export const EDITABLE_CODE_PX = 10;

/** Opacity of ports labels, widgets and type names. */
export function detailAlpha(zoom: number): number {
  return smoothstep(0.34, 0.52, zoom);
}

/**
 * From this zoom a card's title is drawn in its header, when it fits there; below it, or when
 * it does not fit, it is drawn above the card at a constant screen size (wrapped, not cut).
 * A switch, not a cross-fade: a card shows one title at every zoom, never two half-faded.
 */
export const HEADER_TITLE_ZOOM = 0.5;

/** Whether a card's title goes in its header (else above the card). */
export function titleInHeader(zoom: number, fitsHeader: boolean): boolean {
  return zoom >= HEADER_TITLE_ZOOM && fitsHeader;
}

/** Opacity of code text, from its font size on screen. */
export function codeTextAlpha(fontWorld: number, zoom: number): number {
  // under 2 % opacity until 9 px, full by 10.2 px: gradual enough that a 1 % zoom step never jumps
  return smoothstep(CODE_TEXT_PX - 0.1, CODE_TEXT_PX + 1.2, fontWorld * zoom);
}

/** Whether a code box is big enough on screen to be edited in place. */
export function codeEditable(fontWorld: number, zoom: number): boolean {
  return fontWorld * zoom >= EDITABLE_CODE_PX;
}

/** Opacity of text with a world font size, fading out as it nears unreadable sizes. */
export function textAlpha(fontWorld: number, zoom: number): number {
  return smoothstep(MIN_TEXT_PX, MIN_TEXT_PX + 0.6, fontWorld * zoom);
}

/**
 * Opacity of parameter widgets: with the details, and no further out than their labels are
 * readable (a bar with no name or value says nothing). Hit-testing follows it.
 */
export function widgetAlpha(zoom: number): number {
  return detailAlpha(zoom) * textAlpha(WIDGET_FONT, zoom);
}
