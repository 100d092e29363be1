// The slow case, a lecture hall's Wi-Fi and a student's laptop, through the DevTools protocol: the load
// benchmark's throttled cases and the throttled trace share it.
import type { Page } from 'playwright-core';

/** CPU 4× slower, 150 ms round trip, 1.6 Mb/s down, 0.75 Mb/s up. */
export const THROTTLE = { cpuRate: 4, latencyMs: 150, downloadBitsPerSecond: 1.6e6, uploadBitsPerSecond: 0.75e6 };

/** Slows `page` before it loads: its renderer's CPU and its network. */
export async function throttle(page: Page): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: THROTTLE.cpuRate });
  await cdp.send('Network.enable');
  await cdp.send('Network.emulateNetworkConditions', {
    offline: false,
    latency: THROTTLE.latencyMs,
    downloadThroughput: THROTTLE.downloadBitsPerSecond / 8,
    uploadThroughput: THROTTLE.uploadBitsPerSecond / 8,
  });
}
