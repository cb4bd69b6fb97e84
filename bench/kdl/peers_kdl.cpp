// The bench/peers.sh harness of Orocos KDL (Debian liborocos-kdl-dev).
//
// The chain is built from the pose file's TTRAN record: a fixed segment for the base
// (RK_OFFSET), six revolute segments Joint(RotZ) + Frame::DH(a, alpha, d, theta0) — KDL's
// standard DH frame Rz(theta0)·Tz(d)·Tx(a)·Rx(alpha) after the joint's Rz(q), i.e. spec §2's
// A_i = Rz(q + theta0)·Tz(d)·Tx(a)·Rx(alpha) — and a fixed segment for the tool
// (FLANSCH_KORR). Units are the set's: mm and rad, so KDL's eps of 1e-9 is 1e-9 mm (and
// 1e-9 rad). The bench machine data has no coupling and PM_1 = +1, so q = MK·π/180.
//
//   vtran:     ChainFkSolverPos_recursive, then GetRPY (R = Rz(yaw)·Ry(pitch)·Rx(roll) is
//              O, A, T) and degrees, compared with the target pose.
//   rtran:     IMPL kdl_nr_jl: ChainIkSolverPos_NR_JL (pinv velocity solver, joint limits
//              ±2π, 100 iterations, eps 1e-9); IMPL kdl_lma: ChainIkSolverPos_LMA (weights
//              all 1, eps 1e-9, 500 iterations). Seeded with the set's old axes; the
//              target frame is built from X, Y, Z, O, A, T inside the timed region (as
//              RTRANP35 does); the result's pose is checked afterwards with KDL's own FK.
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/frames.hpp>

#include <memory>
#include <string>
#include <vector>

#include "peers.h"
#include "rho3_trafo.h"

namespace {

const double DEG = 3.14159265358979323846 / 180.0;

KDL::Frame pose_frame(const double *v)
{
    return KDL::Frame(KDL::Rotation::RPY(v[5] * DEG, v[4] * DEG, v[3] * DEG),
                      KDL::Vector(v[0], v[1], v[2]));
}

KDL::Chain chain_of(const TTRAN &t)
{
    const double *l = t.ACHS_LANG.VEC;
    const double h = 3.14159265358979323846 / 2.0;
    // (theta0, d, a, alpha) per joint, spec §2.
    const double dh[6][4] = {{h, l[0], l[2], h},     {h, 0.0, l[1], 0.0}, {0.0, 0.0, l[3], h},
                             {h, l[4], l[5], h},     {0.0, 0.0, -l[5], -h}, {0.0, l[6], 0.0, 0.0}};
    KDL::Chain c;
    c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), pose_frame(t.RK_OFFSET)));
    for (const auto &j : dh)
        c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(j[2], j[3], j[1], j[0])));
    c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), pose_frame(t.FLANSCH_KORR)));
    return c;
}

void frame_err(const KDL::Frame &a, const KDL::Frame &b, double *mm, double *rot)
{
    *mm = (a.p - b.p).Norm();
    double e = 0.0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) e = std::max(e, std::fabs(a.M(i, j) - b.M(i, j)));
    *rot = e;
}

} // namespace

int main(int argc, char **argv)
{
    peers_args a;
    peers_args_parse(argc, argv, &a);
    TTRAN t;
    std::memcpy(&t, a.set.tran, sizeof t);
    const double *f = t.KOPPL_FAKTOR.VEC;
    if (t.RESERV1_BYTE != 1 || f[0] != 0.0 || f[1] != 0.0 || f[2] != 0.0 || f[3] != 0.0)
        peers_die("KDL harness: the machine data must have PM_1 = +1 and no coupling");
    const std::string impl = a.impl;
    if (impl != "kdl_nr_jl" && impl != "kdl_lma") peers_die("IMPL is kdl_nr_jl or kdl_lma");

    KDL::Chain chain = chain_of(t);
    const unsigned n = chain.getNrOfJoints();
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::ChainIkSolverVel_pinv vel(chain);
    KDL::JntArray qmin(n), qmax(n);
    for (unsigned i = 0; i < n; i++) {
        qmin(i) = -2.0 * 3.14159265358979323846;
        qmax(i) = 2.0 * 3.14159265358979323846;
    }
    std::unique_ptr<KDL::ChainIkSolverPos> ik;
    if (impl == "kdl_nr_jl")
        ik.reset(new KDL::ChainIkSolverPos_NR_JL(chain, qmin, qmax, fk, vel, 100, 1e-9));
    else {
        Eigen::Matrix<double, 6, 1> w;
        w.setOnes();
        ik.reset(new KDL::ChainIkSolverPos_LMA(chain, w, 1e-9, 500, 1e-15));
    }

    const size_t m = a.to - a.from;
    std::vector<peers_sample> s(m);
    KDL::JntArray q(n), q_out(n);
    for (int timed = 0; timed < 2; timed++)
        for (size_t i = a.from; i < a.to; i++) {
            const peers_pose &p = a.set.poses[i];
            double out[6];
            double t0 = peers_now();
            for (unsigned k = 0; k < n; k++) q(k) = p.mk[k] * DEG;
            KDL::Frame fr;
            int rc = fk.JntToCart(q, fr);
            double roll, pitch, yaw;
            fr.M.GetRPY(roll, pitch, yaw);
            out[0] = fr.p.x(); out[1] = fr.p.y(); out[2] = fr.p.z();
            out[3] = yaw / DEG; out[4] = pitch / DEG; out[5] = roll / DEG;
            double t1 = peers_now();
            if (!timed) continue;
            peers_sample &r = s[i - a.from];
            r.ns = peers_elapsed(t0, t1, a.overhead);
            r.code = rc >= 0 ? 0 : rc;
            if (rc >= 0) peers_pose_err(p.rk, out, &r.err_mm, &r.err_rot);
            else r.err_mm = r.err_rot = NAN;
        }
    peers_write(a.dir, a.impl, "vtran", s.data(), m);

    for (int timed = 0; timed < 2; timed++)
        for (size_t i = a.from; i < a.to; i++) {
            const peers_pose &p = a.set.poses[i];
            double mk[6];
            double t0 = peers_now();
            KDL::Frame goal = pose_frame(p.rk);
            for (unsigned k = 0; k < n; k++) q(k) = p.old_mk[k] * DEG;
            int rc = ik->CartToJnt(q, goal, q_out);
            for (unsigned k = 0; k < n; k++) mk[k] = q_out(k) / DEG;
            double t1 = peers_now();
            if (!timed) continue;
            peers_sample &r = s[i - a.from];
            r.ns = peers_elapsed(t0, t1, a.overhead);
            r.code = rc >= 0 ? 0 : rc;
            r.err_mm = r.err_rot = NAN;
            if (rc >= 0) {
                KDL::Frame got;
                for (unsigned k = 0; k < n; k++) q(k) = mk[k] * DEG;
                fk.JntToCart(q, got);
                frame_err(goal, got, &r.err_mm, &r.err_rot);
            }
        }
    peers_write(a.dir, a.impl, "rtran", s.data(), m);
    free(a.set.poses);
    return 0;
}
