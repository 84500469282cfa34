// requestFrame: one animation frame runs each task once, plus what those tasks ask for; a task asked again from its own run waits for the next frame.
import { afterEach, describe, expect, it, vi } from 'vitest';

/** A window whose animation frames the test runs one at a time. */
function frameWindow(): { frames: (() => void)[] } {
  const frames: (() => void)[] = [];
  vi.stubGlobal('requestAnimationFrame', (cb: () => void) => frames.push(cb));
  return { frames };
}

async function scheduler(): Promise<typeof import('../../src/view/frameScheduler')> {
  vi.resetModules();
  return import('../../src/view/frameScheduler');
}

afterEach(() => {
  vi.unstubAllGlobals();
});

describe('requestFrame', () => {
  it('runs a task asked for twice before the frame once, in one animation frame', async () => {
    const { frames } = frameWindow();
    const { requestFrame } = await scheduler();
    const task = vi.fn();
    requestFrame(task);
    requestFrame(task);
    expect(frames).toHaveLength(1);
    frames.shift()?.();
    expect(task).toHaveBeenCalledTimes(1);
    expect(frames).toHaveLength(0);
  });

  it('runs in the same frame a task that a frame task asks for, without asking for another frame', async () => {
    const { frames } = frameWindow();
    const { requestFrame } = await scheduler();
    const order: string[] = [];
    const place = (): void => {
      order.push('place');
    };
    requestFrame(() => {
      order.push('draw');
      requestFrame(place);
    });
    frames.shift()?.();
    expect(order).toEqual(['draw', 'place']);
    expect(frames).toHaveLength(0);
  });

  it('lets a task that asks for itself again run once per frame (an animation steps once per frame)', async () => {
    const { frames } = frameWindow();
    const { requestFrame } = await scheduler();
    let steps = 0;
    const step = (): void => {
      steps++;
      requestFrame(step);
    };
    requestFrame(step);
    frames.shift()?.();
    expect(steps).toBe(1);
    expect(frames).toHaveLength(1);
    frames.shift()?.();
    expect(steps).toBe(2);
  });

  it('keeps scheduling frames after a task throws', async () => {
    const { frames } = frameWindow();
    const { requestFrame } = await scheduler();
    const later = vi.fn();
    requestFrame(() => {
      requestFrame(later);
      throw new Error('boom');
    });
    expect(() => frames.shift()?.()).toThrow('boom');
    // The task asked for before the throw still gets a frame.
    expect(frames).toHaveLength(1);
    frames.shift()?.();
    expect(later).toHaveBeenCalledTimes(1);
    const next = vi.fn();
    requestFrame(next);
    frames.shift()?.();
    expect(next).toHaveBeenCalledTimes(1);
  });
});
