// The key map of docs/shortcuts.md, shared with the desktop viewer: one row per key, the action
// it runs, and the text the help dialog shows. Keys typed into a text field are left alone.

export const KEY_MAP = [
  { keys: ['ArrowRight'], shift: false, action: 'next', help: ['→ / ←', 'next / previous event'] },
  { keys: ['ArrowLeft'], shift: false, action: 'previous' },
  { keys: ['ArrowRight'], shift: true, action: 'step_over',
    help: ['Shift+→ / Shift+←', 'step over: the next / previous event of the same search context (a reroute is skipped whole)'] },
  { keys: ['ArrowLeft'], shift: true, action: 'step_over_back' },
  { keys: ['ArrowDown'], action: 'step_into', help: ['↓', 'step into (from a reroute_started: the reroute\'s first event)'] },
  { keys: ['ArrowUp'], action: 'step_out', help: ['↑', 'step out of the reroute the current event is in'] },
  { keys: ['PageDown'], action: 'forward1000', help: ['PageDown / PageUp', '1000 events forward / back'] },
  { keys: ['PageUp'], action: 'back1000' },
  { keys: ['Home'], action: 'first', help: ['Home / End', 'first / last event'] },
  { keys: ['End'], action: 'last' },
  { keys: ['n', 'N'], shift: false, action: 'next_kind', help: ['N / Shift+N', 'next / previous event of the kind chosen in the kind selector'] },
  { keys: ['n', 'N'], shift: true, action: 'previous_kind' },
  { keys: ['r', 'R'], shift: false, action: 'next_revision', help: ['R / Shift+R', 'next / previous graph revision'] },
  { keys: ['r', 'R'], shift: true, action: 'previous_revision' },
  { keys: ['s', 'S'], shift: false, action: 'next_solution', help: ['S / Shift+S', 'next / previous solution'] },
  { keys: ['s', 'S'], shift: true, action: 'previous_solution' },
  { keys: ['e', 'E'], shift: false, action: 'next_evaluation', help: ['E / Shift+E', 'next / previous goal evaluation (goal_edge_cost_updated)'] },
  { keys: ['e', 'E'], shift: true, action: 'previous_evaluation' },
  { keys: ['F5'], shift: false, action: 'next_breakpoint', help: ['F5 / Shift+F5', 'run to the next / previous breakpoint hit'] },
  { keys: ['F5'], shift: true, action: 'previous_breakpoint' },
  { keys: ['F9'], action: 'toggle_breakpoint', help: ['F9', 'toggle a breakpoint on the selected node'] },
  { keys: [' '], action: 'play', help: ['Space', 'play / pause'] },
  { keys: ['+', '='], action: 'faster', help: ['+ / -', 'play faster / slower'] },
  { keys: ['-', '_'], action: 'slower' },
  { keys: ['g', 'G'], action: 'goto', help: ['G', 'go to event number'] },
  { keys: ['b', 'B'], action: 'bookmark', help: ['B', 'bookmark the current event'] },
  { keys: ['f', 'F'], action: 'fit', help: ['F', 'fit the view to the search'] },
  { keys: ['1'], action: 'panel1', help: ['1, 2, 3', 'show only panel 1, 2 or 3; 0 shows every panel'] },
  { keys: ['2'], action: 'panel2' },
  { keys: ['3'], action: 'panel3' },
  { keys: ['0'], action: 'panels_all' },
  { keys: ['o', 'O'], action: 'overlay', help: ['O', 'overlay the hypotheses in one panel / side by side'] },
  { keys: ['Escape'], action: 'clear_selection', help: ['Esc', 'clear the selection'] },
  { keys: [']'], action: 'next_cycle', help: ['] / [', 'next / previous cycle of a recorded drive'] },
  { keys: ['['], action: 'previous_cycle' },
  { keys: ['?', 'F1'], action: 'help', help: ['?, F1', 'help'] },
];

// The action of a key event, or null. Shift matters only where the map says so.
export function actionFor(event) {
  if (event.ctrlKey || event.metaKey || event.altKey) return null;
  for (const row of KEY_MAP) {
    if (!row.keys.includes(event.key)) continue;
    if (row.shift !== undefined && row.shift !== event.shiftKey) continue;
    return row.action;
  }
  return null;
}

function typingInto(target) {
  if (!target || !target.tagName) return false;
  const tag = target.tagName.toLowerCase();
  if (tag === 'textarea' || target.isContentEditable) return true;
  if (tag !== 'input') return false;
  return !['range', 'checkbox', 'radio', 'button', 'submit'].includes(target.type);
}

// Calls run(action) for each mapped key pressed outside a text field.
export function installKeys(run) {
  window.addEventListener('keydown', (event) => {
    if (typingInto(event.target) && event.key !== 'Escape' && event.key !== 'F1' && event.key !== 'F5') return;
    const action = actionFor(event);
    if (!action) return;
    event.preventDefault();
    run(action);
  });
}

export function fillHelp(table) {
  table.replaceChildren(...KEY_MAP.filter((r) => r.help).map((r) => {
    const tr = document.createElement('tr');
    for (const text of r.help) {
      const td = document.createElement('td');
      td.textContent = text;
      tr.append(td);
    }
    return tr;
  }));
}
