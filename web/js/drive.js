// The Drive tab: a recorded closed-loop drive (GET /drives/{id}), stepped by cycle as well as by
// event. A cycle's search opens as the trace at the same step, clamped ("cycle 17, event 40 233");
// the playback picture shows the truth, the cycle's newest map, the path driven so far, the plan
// and the vehicle. Play advances one cycle per cycle period; [ and ] step a cycle.
import { api, enc } from './api.js';

const $ = (id) => document.getElementById(id);

export function setupDrive(app, { openTrace, setView, status }) {
  let drive = null;
  let timer = null;

  const describe = (c, n) => {
    const vs = c.vs_previous ? `, ${c.vs_previous.mean_deviation.toFixed(2)} m from the last plan` +
      `${c.vs_previous.side_switches ? `, ${c.vs_previous.side_switches} side switch` : ''}` : '';
    return `cycle ${c.cycle} of ${n} · t = ${c.time.toFixed(1)} s · ${c.status} · ` +
      `${(c.planning_time * 1000).toFixed(0)} ms, ${c.expansions} expansions${vs}`;
  };

  const show = async (k, { open = true } = {}) => {
    if (!drive) return;
    const n = drive.cycle_list.length;
    const cycle = Math.max(0, Math.min(n - 1, k));
    app.view.cycle = cycle;
    const c = drive.cycle_list[cycle];
    $('drive-cycle').value = String(cycle);
    $('drive-cycle-number').value = String(cycle);
    $('drive-cycle-text').textContent = describe(c, n);
    $('drive-playback').src = `/api/v1/drives/${enc(drive.id)}/cycles/${cycle}/playback.svg?width=480`;
    if (open && c.trace) {
      const step = app.view.trace ? app.view.step : 0;
      await openTrace(c.trace, { step });  // clamped to the cycle's events
      const sel = $('trace');  // the header's list leaves a drive's cycles out
      if (![...sel.options].some((o) => o.value === c.trace)) sel.append(new Option(`${c.trace} (drive cycle)`, c.trace));
      sel.value = c.trace;
    }
    document.body.dataset.cycle = String(cycle);
  };

  const load = async (id, cycle = 0) => {
    stop();
    app.view.drive = id;
    if (!id) {
      drive = null;
      $('drive-controls').classList.add('hidden');
      setView({ cycle: '' });
      return;
    }
    try {
      drive = await api.drive(id);
    } catch (e) {
      status(e.message, true);
      return;
    }
    $('drive-controls').classList.remove('hidden');
    $('drive-summary').textContent = `${drive.scenario} #${drive.index}, ${drive.mode.toUpperCase()} over ` +
      `${drive.hypotheses} maps: ${drive.outcome} after ${drive.time.toFixed(1)} s, ${drive.distance.toFixed(1)} m, ` +
      `${drive.side_switches} side switches, ${drive.collisions} collisions`;
    const max = String(drive.cycle_list.length - 1);
    $('drive-cycle').max = max;
    $('drive-cycle-number').max = max;
    await show(cycle);
  };

  const stop = () => {
    if (timer) clearInterval(timer);
    timer = null;
    $('drive-play').textContent = '▶ play drive';
  };
  const play = () => {
    if (timer) return stop();
    if (!drive) return;
    $('drive-play').textContent = '⏸ pause';
    timer = setInterval(() => {
      if (app.view.cycle >= drive.cycle_list.length - 1) return stop();
      show(app.view.cycle + 1).catch((e) => status(e.message, true));
    }, 1000 / (drive.cycle_hz || 2));
  };
  const step = (d) => { if (drive) show(app.view.cycle + d).catch((e) => status(e.message, true)); };

  const init = async () => {
    let drives = [];
    try {
      drives = await api.drives();
    } catch (e) {
      status(e.message, true);
    }
    const sel = $('drive');
    sel.replaceChildren(new Option('(no drive)', ''), ...drives.map((d) =>
      new Option(`${d.id} (${d.mode}, ${d.cycles} cycles, ${d.outcome})`, d.id)));
    $('drive-tab-empty').classList.toggle('hidden', drives.length > 0);
    sel.addEventListener('change', () => load(sel.value));
    $('drive-cycle').addEventListener('input', () => show(Number($('drive-cycle').value)));
    $('drive-cycle-number').addEventListener('change', () => show(Number($('drive-cycle-number').value)));
    $('drive-prev').addEventListener('click', () => step(-1));
    $('drive-next').addEventListener('click', () => step(1));
    $('drive-play').addEventListener('click', play);
    if (app.view.drive && drives.some((d) => d.id === app.view.drive)) {
      sel.value = app.view.drive;
      // The link's trace and step stay: the cycle's search opens at the link's step.
      await load(app.view.drive, Number(app.view.cycle) || 0);
    } else if (app.view.drive) {
      status(`no drive '${app.view.drive}' on this server (the Drive tab lists them)`, true);
      app.view.drive = '';
      app.view.cycle = '';
    }
  };
  return { init, step, play };
}
