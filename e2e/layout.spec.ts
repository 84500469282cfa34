// Issue 10 §5, §6, §9, §10: the lab fits its frame and its screen, every tool is reachable, text is readable, landmarks and headings are there.
import AxeBuilder from '@axe-core/playwright';
import { expect, test, type Page } from '@playwright/test';
import { settle } from './support/gestures';

const lab = '.lab:not([hidden])';

async function pageSize(page: Page): Promise<{ sw: number; sh: number; w: number; h: number }> {
  return page.evaluate(() => ({ sw: document.documentElement.scrollWidth, sh: document.documentElement.scrollHeight, w: innerWidth, h: innerHeight }));
}

/** Everything a student can use in the side column is on screen, or one tap away behind a visible tab. */
async function expectSideReachable(page: Page, state: string): Promise<void> {
  const viewport = page.viewportSize();
  if (!viewport) throw new Error('no viewport');
  for (const selector of ['.mode-selector', '.readout', '.panel-joint', '.panel-complex']) {
    const el = page.locator(`${lab} ${selector}`);
    if ((await el.count()) === 0 || !(await el.isVisible())) continue;
    const box = await el.boundingBox();
    if (!box) continue;
    expect(box.y + box.height, `${selector} above the fold with ${state}`).toBeLessThanOrEqual(viewport.height + 1);
  }
}

test.describe('embedded at 320×480, every robot × modes × panels: no page scroll, p1 keeps the free space', () => {
  test.use({ viewport: { width: 320, height: 480 } });
  for (const robot of ['five-bar', '3rrr']) {
    test(robot, async ({ page }) => {
      for (const modes of ['', '&modes=fk', '&modes=ik']) {
        for (const panels of ['', '&panels=p2', '&panels=p3', '&panels=p4', '&panels=p2,p4']) {
          const state = `robot=${robot}&embed=1${modes}${panels}`;
          await page.goto(`./?${state}`);
          await settle(page);
          const size = await pageSize(page);
          expect(size.sh, `page height with ${state}`).toBeLessThanOrEqual(size.h);
          expect(size.sw, `page width with ${state}`).toBeLessThanOrEqual(size.w);
          const p1 = await page.locator(`${lab} .panel-robot`).boundingBox();
          expect(p1?.height ?? 0, `p1 height with ${state}`).toBeGreaterThanOrEqual(120);
          await expectSideReachable(page, state);
          // Behind each tab: its section, on screen.
          const tabs = page.locator(`${lab} .side-tab:visible`);
          for (let i = 0; i < (await tabs.count()); i++) {
            await tabs.nth(i).click();
            await expectSideReachable(page, `${state}, tab ${String(i + 1)}`);
            expect((await pageSize(page)).sh).toBeLessThanOrEqual(size.h);
          }
        }
      }
    });
  }
});

for (const { width, lang } of [
  { width: 360, lang: 'en' },
  { width: 412, lang: 'es' },
]) {
  test.describe(`a ${String(width)} px phone in ${lang}`, () => {
    test.use({ viewport: { width, height: 800 } });
    test('every tool of the tools row is on screen', async ({ page }) => {
      for (const robot of ['five-bar', '3rrr']) {
        await page.goto(`./?robot=${robot}&lang=${lang}`);
        const tools = page.locator('.app-tools > :not([hidden])');
        expect(await tools.count()).toBeGreaterThanOrEqual(8);
        for (let i = 0; i < (await tools.count()); i++) {
          const box = await tools.nth(i).boundingBox();
          expect(box, `tool ${String(i + 1)}`).not.toBeNull();
          if (!box) continue;
          expect(box.x).toBeGreaterThanOrEqual(0);
          expect(box.x + box.width, `tool ${String(i + 1)} of ${robot}`).toBeLessThanOrEqual(width);
        }
        expect((await pageSize(page)).sw).toBeLessThanOrEqual(width);
      }
    });
    test('no label of the tools row is cut ("Diseño." on a phone, issue 20 §5)', async ({ page }) => {
      for (const robot of ['five-bar', '3rrr']) {
        await page.goto(`./?robot=${robot}&lang=${lang}`);
        const cut = await page.locator('.app-tools > :not([hidden])').evaluateAll((els) =>
          els.flatMap((el) => {
            if (!(el instanceof HTMLSelectElement)) return el.scrollWidth > el.clientWidth + 1 ? [el.textContent] : [];
            // A menu shows its chosen option's text beside its arrow: the text must fit the box less its padding and the arrow.
            const style = getComputedStyle(el);
            const ctx = document.createElement('canvas').getContext('2d');
            if (!ctx) return ['no canvas'];
            ctx.font = `${style.fontWeight} ${style.fontSize} ${style.fontFamily}`;
            const text = el.selectedOptions[0]?.textContent ?? '';
            const room = el.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight) - 16;
            return ctx.measureText(text).width > room ? [`${text} (${String(Math.round(ctx.measureText(text).width))} px in ${String(Math.round(room))})`] : [];
          }),
        );
        expect(cut, `cut labels of ${robot} in ${lang}`).toEqual([]);
      }
    });
  });
}

test('on the device screen both labs fit without page scroll, in both modes', async ({ page }) => {
  for (const query of ['robot=five-bar', 'robot=five-bar&mode=ik', 'robot=3rrr', 'robot=3rrr&mode=ik']) {
    await page.goto(`./?${query}`);
    await settle(page);
    const size = await pageSize(page);
    expect(size.sh, query).toBeLessThanOrEqual(size.h + 1);
  }
});

test.describe('a 1366×768 desktop', () => {
  test.use({ viewport: { width: 1366, height: 768 } });
  test('readout, branch line and axis labels are at least 14 px', async ({ page }) => {
    await page.goto('./?robot=five-bar&mode=ik&x=3&y=3');
    await settle(page);
    for (const selector of ['.readout dd', '.readout dt', '.branch-line']) {
      const size = await page.locator(`${lab} ${selector}`).first().evaluate((el) => parseFloat(getComputedStyle(el).fontSize));
      expect(size, selector).toBeGreaterThanOrEqual(14);
    }
    // The complex φ plane uses the side column's height, not a 200 px strip.
    await page.goto('./?robot=3rrr');
    const complex = await page.locator(`${lab} .panel-complex`).boundingBox();
    expect(complex?.height ?? 0).toBeGreaterThan(300);
  });
});

test('landmarks and headings: the tools row is inside a landmark, and embed mode has a heading', async ({ page }) => {
  for (const query of ['robot=five-bar', 'robot=3rrr&embed=1']) {
    await page.goto(`./?${query}`);
    await settle(page);
    const result = await new AxeBuilder({ page }).withRules(['region', 'page-has-heading-one', 'landmark-one-main', 'landmark-unique']).analyze();
    expect(
      result.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(' | ')}`),
      query,
    ).toEqual([]);
  }
});

test('the notice over p1 moves off the handles and the tick labels: no handle centre and no label under it', async ({ page }) => {
  // Targets below and above the workspace: the gripper (and its broken bars) sit at p1's lower, then upper edge; a 3RRR
  // platform far outside its workspace puts handles at both edges, and the notice takes a corner, half as wide.
  for (const query of ['robot=five-bar&mode=ik&x=0.5&y=-2.6', 'robot=five-bar&mode=ik&x=3&y=3', 'robot=3rrr&mode=ik&x=3&y=3', 'robot=3rrr&mode=ik&x=0.5&y=4']) {
    await page.goto(`./?${query}`);
    await settle(page);
    const notice = page.locator(`${lab} .notice`);
    await expect(notice, query).toBeVisible();
    const box = await notice.boundingBox();
    if (!box) throw new Error('no notice box');
    const centres = await page.locator(`${lab} .panel-robot .handle:not([data-role="inactive"])`).evaluateAll((els) =>
      els.map((e) => {
        const r = e.getBoundingClientRect();
        return { name: e.getAttribute('data-handle'), x: r.x + r.width / 2, y: r.y + r.height / 2 };
      }),
    );
    for (const c of centres) {
      const under = c.x >= box.x && c.x <= box.x + box.width && c.y >= box.y && c.y <= box.y + box.height;
      expect(under, `${String(c.name)} under the notice with ${query}`).toBe(false);
    }
    // Nor any of p1's tick labels (issue 20 §5).
    const labels = await page.locator(`${lab} .panel-robot .panel-grid text`).evaluateAll((els) =>
      els.map((e) => {
        const r = e.getBoundingClientRect();
        return { text: e.textContent, x: r.x, y: r.y, width: r.width, height: r.height };
      }),
    );
    expect(labels.length).toBeGreaterThan(3);
    for (const l of labels) {
      const covered = l.x < box.x + box.width && box.x < l.x + l.width && l.y < box.y + box.height && box.y < l.y + l.height;
      expect(covered, `the tick label ${l.text} under the notice with ${query}`).toBe(false);
    }
  }
});
