// Runs book/explorer/kinematics.mjs over the cases of tests/test_explorer_parity.py.
//
//   node tests/explorer_parity.mjs CASES.json > RESULTS.json
//
// CASES.json: [{pose: {beta, gamma, z0}, design: {l, e1, e2, H}, modes: [4]}, ...].
// Writes one result per case: the module's answers, or the error it threw
// ({error: {name, message, branch}}). NaN is written as null (JSON has no NaN).
import { readFileSync } from "node:fs";
import * as K from "../book/explorer/kinematics.mjs";

const cases = JSON.parse(readFileSync(process.argv[2], "utf8"));

function run({ pose, design, modes }) {
  try {
    const e = K.evaluate(pose, design, modes);
    const t = K.transmission(pose, design, modes);
    return {
      theta: e.theta,
      proximal: e.proximal,
      joint: e.joint,
      elbows: e.elbows,
      platform: e.platform,
      toolTip: e.points.toolTip,
      reachMargin: K.reachMargins(pose, design),
      stretchedHeight: e.stretchedHeight,
      lambda: t.lambda,
      eta: t.eta,
      Gamma: t.Gamma,
      conditioning: t.conditioning,
      evaluateGamma: e.transmission.Gamma,
    };
  } catch (err) {
    if (!(err instanceof K.KinematicsError)) throw err;
    return { error: { name: err.name, message: err.message, branch: err.branch ?? null } };
  }
}

const results = cases.map(run);
process.stdout.write(JSON.stringify(results, (key, value) =>
  (typeof value === "number" && !Number.isFinite(value) ? null : value)));
