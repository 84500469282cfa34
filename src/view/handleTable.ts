// The interaction table's rows (robot.ts HandleDecl) as Handle specs: the role, hint and action of the mode the model is in.
import type { Catalogue } from '../i18n/en';
import type { HandleRole, HandleSpec } from './Handle';
import type { HandleAction, HandleDecl, RobotModel } from './robot';

export type HandleTableOptions = {
  readonly text: Catalogue;
  /** lock=geometry: the magenta handles are inactive. */
  readonly geometryLocked: () => boolean;
  /** A drag began or ended (roots are tapped, never dragged, and do not report). */
  readonly onDrag: (active: boolean) => void;
};

/** What a view may put in place of the row's own (a root's spoken name, its disc fanned out from its neighbours). */
export type HandleOverride = Partial<Pick<HandleSpec, 'label' | 'position'>>;

/** The Handle spec of one row of the table, for `model`. */
export function handleSpec<M extends RobotModel>(row: HandleDecl<M>, model: M, options: HandleTableOptions, override: HandleOverride = {}): HandleSpec {
  const action = (): HandleAction<M> | null => (model.state.mode === 'fk' ? row.fk : row.ik);
  const role = (): HandleRole => {
    const a = action();
    if (!a || (row.kind === 'geometry' && options.geometryLocked())) return 'inactive';
    if ('drag' in a) return 'drag';
    return !a.when || a.when(model) ? 'tap' : 'inactive';
  };
  return {
    name: row.name,
    kind: row.kind,
    ...(override.label ? { label: override.label } : {}),
    position: override.position ?? (() => row.at(model)),
    role,
    hint: () => action()?.hint(options.text, model) ?? '',
    drag: (q) => {
      const a = action();
      if (a && 'drag' in a) a.drag(model, q);
    },
    nudge: (dx, dy, fine) => {
      const a = action();
      if (a && 'drag' in a) a.nudge(model, dx, dy, fine);
    },
    tap: () => {
      const a = action();
      if (a && 'tap' in a) a.tap(model);
    },
    ...(row.kind === 'root' ? {} : { dragState: options.onDrag }),
  };
}
