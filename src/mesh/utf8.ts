/**
 * UTF-8 text from and to bytes. TextDecoder and TextEncoder exist in every browser, worker
 * and Node, but not in the ES2022 library the DOM-free layers type-check against
 * (tsconfig.core.json), so they are reached through globalThis with their few methods typed.
 */
const codecs = globalThis as unknown as {
  readonly TextDecoder: new () => { decode(bytes: Uint8Array): string };
  readonly TextEncoder: new () => { encode(text: string): Uint8Array };
};

export function decodeUtf8(bytes: Uint8Array): string {
  return new codecs.TextDecoder().decode(bytes);
}

export function encodeUtf8(text: string): Uint8Array {
  return new codecs.TextEncoder().encode(text);
}
