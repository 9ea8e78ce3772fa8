/** The renderer for a command, or an environment error (exit 3) saying what to install. */
import type { EglDevice } from '../node/EglDevice';
import { sharedDevice } from '../node/sharedDevice';
import { CliError, EXIT } from './exitCodes';

/** Opens the shared Mesa device; a missing addon or EGL becomes a CliError with exit code 3. */
export function openDevice(): EglDevice {
  try {
    return sharedDevice();
  } catch (e) {
    throw new CliError(
      `cannot start the headless renderer: ${(e instanceof Error ? e.message : String(e)).replace(/^texgraph: /, '')}`,
      EXIT.environment,
    );
  }
}
