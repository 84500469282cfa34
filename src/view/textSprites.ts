// Pre-rendered text for canvas layers redrawn every frame: one drawImage blit per label instead of a fillText layout.

export type TextStyle = { readonly font: string; readonly size: number; readonly colour: string };

type Sprite = { image: HTMLCanvasElement; width: number; height: number; dpr: number };

const sprites = new Map<TextStyle, Map<string, Sprite>>();
/** Enough for every label and root number in both labs at a couple of pixel ratios; a bound, not a working size. */
const MAX_PER_STYLE = 256;

function render(text: string, style: TextStyle, dpr: number): Sprite {
  const image = document.createElement('canvas');
  const measure = image.getContext('2d');
  let width = Math.ceil(style.size * 0.7 * text.length) + 4;
  if (measure) {
    measure.font = style.font;
    width = Math.ceil(measure.measureText(text).width) + 4;
  }
  const height = Math.ceil(style.size * 1.6) + 2;
  image.width = Math.max(1, Math.round(width * dpr));
  image.height = Math.max(1, Math.round(height * dpr));
  const ctx = image.getContext('2d');
  if (ctx) {
    ctx.scale(dpr, dpr);
    ctx.font = style.font;
    ctx.fillStyle = style.colour;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(text, width / 2, height / 2);
  }
  return { image, width, height, dpr };
}

/**
 * Draws `text` centred on (x, y) in CSS pixels of a context scaled by `dpr`, from a sprite made on first use.
 * The sprite lands on whole device pixels, so it is exactly as crisp as fillText.
 */
export function drawText(ctx: CanvasRenderingContext2D, text: string, x: number, y: number, style: TextStyle, dpr: number): void {
  let byText = sprites.get(style);
  if (!byText) {
    byText = new Map();
    sprites.set(style, byText);
  }
  let sprite = byText.get(text);
  if (!sprite || sprite.dpr !== dpr) {
    sprite = render(text, style, dpr);
    if (byText.size >= MAX_PER_STYLE) byText.clear();
    byText.set(text, sprite);
  }
  const left = Math.round((x - sprite.width / 2) * dpr) / dpr;
  const top = Math.round((y - sprite.height / 2) * dpr) / dpr;
  ctx.drawImage(sprite.image, left, top, sprite.width, sprite.height);
}
