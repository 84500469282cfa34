// Notices said with the sheet's row names: the link key becomes the row's label wherever a value names it, and only there.
import { describe, expect, test } from 'vitest';
import { en } from '../../src/i18n/en';
import { formatNotice } from '../../src/i18n';
import { notice, relabelled } from '../../src/model/notice';

describe('relabelled', () => {
  test.each([
    [notice('noticeOutOfRange', { key: 't2', raw: '400', min: '-360', max: '360', unit: '°' }), 't2', 'θ2', 'θ2=400 is outside -360…360°'],
    [notice('noticeOutOfRange', { key: 'phi', raw: '400', min: '-360', max: '360', unit: '°' }), 'phi', 'φ', 'φ=400 is outside -360…360°'],
    [notice('noticeNoRealPosture', { angles: 't1=30, t2=400' }), 't2', 'θ2', 'the angles t1=30, θ2=400 give no real posture'],
    [notice('noticeOutsideWorkspace', { position: 'x=3, y=3' }), 'y', 'Y', 'the position x=3, Y=3 is outside'],
    // Another key that ends like this one (b1 and b) is left alone.
    [notice('noticeOutOfRange', { key: 'b1', raw: '-1', min: '0.05', max: '10', unit: '' }), 'b', 'β', 'b1=-1 is outside'],
  ])('%j with %s as %s says "%s"', (n, key, label, text) => {
    expect(formatNotice(en, relabelled(n, key, label))).toContain(text);
  });
});

describe('relabelled with what the student typed', () => {
  test.each([
    // The sheet sent String(value); the refusal quotes the row's own text.
    [notice('noticeOutOfRange', { key: 'L1', raw: '0.01', min: '0.05', max: '10', unit: '' }), 'L1', 'L₁', '0,01', 'L₁=0,01 is outside 0.05…10'],
    [notice('noticeOutOfRange', { key: 'L1', raw: '0.0314159', min: '0.05', max: '10', unit: '' }), 'L1', 'L₁', 'pi/100', 'L₁=pi/100 is outside'],
    [notice('noticeNoRealPosture', { angles: 't2=400.5' }), 't2', 'θ2', '400,5', 'the angles θ2=400,5 give no real posture'],
    // A notice about another key keeps its own value.
    [notice('noticeOutOfRange', { key: 'b1', raw: '-1', min: '0.05', max: '10', unit: '' }), 'b', 'β', '2', 'b1=-1 is outside'],
  ])('%j for %s typed as %s', (n, key, label, typed, text) => {
    expect(formatNotice(en, relabelled(n, key, label, typed))).toContain(text);
  });
});
