// The first-visit hint's words (issue 20 §4), English and Spanish: apart from the catalogue so that only the hint's lazy part carries them.

export type HintWords = {
  /** Five-bar, forward and inverse kinematics (README "Using the lab"). */
  fiveBarFk: string;
  fiveBarIk: string;
  /** 3RRR forward: with p2 shown (its complex φ plane), and without it (panels= leaves it out). */
  threeRRRFk: string;
  threeRRRFkNoPlane: string;
  threeRRRIk: string;
  /** 3-RPR forward (slide a leg) and inverse (move and turn the platform; no working modes to flip). */
  threeRPRFk: string;
  threeRPRIk: string;
  /** Where the rest is explained, after the hint's sentence. */
  legend: string;
  /** The close button's name. */
  dismiss: string;
};

export const hintWords: Readonly<Record<'en' | 'es', HintWords>> = {
  en: {
    fiveBarFk: 'Drag a yellow disc to turn a crank; tap P to flip the assembly.',
    fiveBarIk: 'Drag P to move the gripper; tap a crank’s disc to flip its working mode.',
    threeRRRFk: 'Drag a yellow disc to turn a crank; tap a root in the φ plane to show that solution.',
    threeRRRFkNoPlane: 'Drag a yellow disc to turn a crank.',
    threeRRRIk: 'Drag G to move the platform and B to turn it; tap a crank’s disc to flip its working mode.',
    threeRPRFk: 'Drag a yellow disc along its leg to slide the leg in or out.',
    threeRPRIk: 'Drag B1 to move the platform and the disc at its centre to turn it.',
    legend: 'The Legend explains every mark.',
    dismiss: 'Dismiss the hint',
  },
  es: {
    fiveBarFk: 'Arrastre un disco amarillo para girar una manivela; toque P para cambiar el modo de ensamblaje.',
    fiveBarIk: 'Arrastre P para mover el efector; toque el disco de una manivela para cambiar su modo de trabajo.',
    threeRRRFk: 'Arrastre un disco amarillo para girar una manivela; toque una raíz del plano φ para ver esa solución.',
    threeRRRFkNoPlane: 'Arrastre un disco amarillo para girar una manivela.',
    threeRRRIk: 'Arrastre G para mover la plataforma y B para girarla; toque el disco de una manivela para cambiar su modo de trabajo.',
    threeRPRFk: 'Arrastre un disco amarillo a lo largo de su pata para sacarla o meterla.',
    threeRPRIk: 'Arrastre B1 para mover la plataforma y el disco de su centro para girarla.',
    legend: 'La Leyenda explica cada marca.',
    dismiss: 'Cerrar la pista',
  },
};
