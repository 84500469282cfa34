// A course page on another origin that frames the lab and records its messages: a small server on its own loopback port.
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Page } from '@playwright/test';

/** A message the lab posted to the course page. */
export type LabMessage = { type: string; query?: string; notices?: string[]; ok?: boolean; reachable?: boolean };

/**
 * Serves course pages from 127.0.0.1 on a free port. (A page faked by routing counts as a public site, and Chrome's
 * local-network checks would then refuse to frame the lab served on 127.0.0.1.)
 */
export class CourseServer {
  origin = '';
  private pages = new Map<string, string>();
  private server: Server | null = null;

  async start(): Promise<void> {
    this.server = createServer((req, res) => {
      const body = this.pages.get(req.url ?? '');
      // Anything else (the browser's favicon request) gets an empty answer rather than a 404 in the console.
      res.writeHead(body ? 200 : 204, { 'content-type': 'text/html' });
      res.end(body ?? '');
    });
    await new Promise<void>((resolve) => this.server?.listen(0, '127.0.0.1', resolve));
    this.origin = `http://127.0.0.1:${String((this.server.address() as AddressInfo).port)}`;
  }

  stop(): void {
    this.server?.close();
  }

  /** Opens a course page that frames `labUrl` (with `attributes` on the iframe, e.g. a sandbox) and records every m-PaRoLa message. */
  async open(page: Page, labUrl: string, attributes = ''): Promise<void> {
    const path = `/course-${String(this.pages.size)}.html`;
    this.pages.set(
      path,
      `<!doctype html><html lang="en"><title>course</title><body><iframe id="lab" title="lab" ${attributes} src="${labUrl}" width="800" height="600"></iframe>
<script>window.received = []; addEventListener('message', (e) => { if (e.data && e.data.source === 'm-parola') window.received.push(e.data); });</script></body></html>`,
    );
    await page.goto(`${this.origin}${path}`);
  }
}

/** Every message the lab has posted to the course page so far. */
export const received = (page: Page): Promise<LabMessage[]> => page.evaluate(() => (window as unknown as { received: LabMessage[] }).received);

/** Posts `message` to the framed lab, as the course page. */
export async function postToLab(page: Page, message: unknown): Promise<void> {
  await page.evaluate((m) => {
    (document.getElementById('lab') as HTMLIFrameElement).contentWindow?.postMessage(m, '*');
  }, message);
}
