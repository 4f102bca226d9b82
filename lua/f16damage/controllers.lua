-- f16damage.controllers: small controllers written against the on_step
-- interface. sas{trim=<trim result controls>, ...gains} returns a function
-- for sim:on_step: a roll-rate damper with wing levelling on the aileron,
-- a yaw damper on the rudder and a pitch damper with attitude hold on the
-- stabilator, all acting around the trimmed commands; gain= scales them
-- all (default 1). Gains in SI
-- (rad of surface per rad or rad/s); signs follow the Stevens & Lewis
-- F-16 surface conventions (positive aileron rolls left, positive rudder
-- yaws left, positive stab pitches down).
local internal = select(2, ...)
local M = {}

local function clamp(x, lim) return x > lim and lim or (x < -lim and -lim or x) end

local options = { "trim", "gain", "k_p", "k_phi", "k_r", "k_beta", "k_q", "k_theta", "theta_rad" }

function M.sas(o)
  assert(type(o) == "table" and type(o.trim) == "table", "sas: {trim = trim_result.controls} required")
  internal.check_keys(o, "sas", "option", options)
  local trim = o.trim
  local g = o.gain or 1 -- scales every gain
  local k_p, k_phi = g * (o.k_p or 0.6), g * (o.k_phi or 1.2)
  local k_r, k_beta = g * (o.k_r or 0.8), g * (o.k_beta or 0.0)
  local k_q, k_theta = g * (o.k_q or 0.8), g * (o.k_theta or 1.0)
  local theta0 = o.theta_rad
  local AIL, RUD, STAB = 21.5 * math.pi / 180, 30 * math.pi / 180, 25 * math.pi / 180
  local cmd = { throttle = trim.throttle }
  return function(s)
    theta0 = theta0 or s.theta_rad
    local p, phi, r, q = s.p_rps, s.phi_rad, s.r_rps, s.q_rps
    cmd.aileron_rad = clamp(trim.aileron_rad + k_p * p + k_phi * phi, AIL)
    cmd.rudder_rad = clamp(trim.rudder_rad + k_r * r - k_beta * s.beta_rad, RUD)
    local de = k_q * q + k_theta * (s.theta_rad - theta0)
    cmd.stab_left_rad = clamp(trim.stab_left_rad + de, STAB)
    cmd.stab_right_rad = clamp(trim.stab_right_rad + de, STAB)
    return cmd
  end
end

return M
