(*============================================================================*)
(* T35_ALL: every IK solution of a flange pose with its configuration label,  *)
(* the port of crates/rho3-t35/src/ik/univariate.rs, all.rs and config.rs,   *)
(* operation for operation (README.md, "Every solution").                     *)
(*                                                                            *)
(* univariate.rs: axes 4 and 6 meet at Q = O5 + L6*TAN(G5/2)*Z6, the arm      *)
(* plane contains axis 1 and Q, so G1 follows from Q in two ways (shoulder    *)
(* branch), the axis-4 direction in that plane from a line cutting the unit   *)
(* circle (the +-PHI branch), and the arm must reach W: one scalar equation   *)
(* per branch. In half-angle coordinates (LAM, MU) = (COS, SIN)(G5/2) the     *)
(* product over the branches, H(G5) = D^2*P+*P-, is a trigonometric           *)
(* polynomial of degree 6: every solution is a root of H.                     *)
(*                                                                            *)
(* all.rs ALLE_LOESUNGEN: H at 13 equispaced G5 gives the Bernstein           *)
(* coefficients on two charts (T35_BERN); certified isolation; undecided      *)
(* intervals resampled on charts of their own (up to LOCAL_LEVELS); at every  *)
(* root the vanishing branches give G1..G3, polished by the Newton of unit    *)
(* T35 with the wrist flip held; merged within MERGE_TOL_RAD; labelled.       *)
(*                                                                            *)
(* config.rs: shoulder (W behind axis 1), elbow (W below the lower-arm line), *)
(* wrist (PM_1*G5 < 0) and the branch index among equal flags by ascending    *)
(* normalised G5, then G1.                                                    *)
(*============================================================================*)
UNIT T35_ALL;

INTERFACE

USES T35, T35_BERN;

CONST
  MAX_LOESUNGEN  = 16;   (* MAX_SOLUTIONS: 12 for this arm, 16 for a 6R      *)
  LOCAL_LEVELS   = 3;    (* resamplings of an undecided interval             *)
  MAX_KARTEN     = 16;   (* MAX_CHARTS, the two global ones included         *)
  MAX_KANDIDATEN = 48;   (* MAX_CANDIDATES: Newton starts polished           *)
  (* config.rs Config::to_byte: bits of the configuration byte              *)
  CFG_BACK = 1; CFG_BELOW = 2; CFG_WRIST_NEG = 4; CFG_INDEX_SHIFT = 3; CFG_INDEX_MAX = 31;

{$WRITEABLECONST OFF}
CONST
  MERGE_TOL_RAD  :REAL = 1.0E-7;   (* two solutions this near in G1..G3, G5 *)
                                   (* (RAD, MODULO 2*PI) ARE ONE              *)
  BRANCH_REL_TOL :REAL = 1.0E-6;   (* a branch vanishes at a root below this *)
                                   (* relative residual                      *)
  BRANCH_ERR_ULPS :REAL = 16.0;    (* rounding unit of the branch functions, *)
                                   (* in EPSILON_D                           *)
  STEEP_SIN5 :REAL = 0.2;          (* below this ABS(SIN G5) a root is       *)
                                   (* refined on the exact branch product    *)
                                   (* before Newton (ZWEIG_VERFEINERN)       *)
  (* ik/continuum.rs: the singular sets                                     *)
  SET_AXIS1_MM :REAL = 1.0E-10;    (* the flange this near axis 1 (MM) ...   *)
  SET_AXIS1_TILT :REAL = 1.0E-13;  (* ... with Z6 this near vertical: axis 1 *)
                                   (* free                                   *)
  NEAR_AXIS1_MM :REAL = 1.0;       (* beside the axis-1 set: the flange this *)
  NEAR_AXIS1_TILT :REAL = 1.0E-12; (* near axis 1 (MM), Z6 this near vertical *)
  SHARED_LINE_MM :REAL = 1.0;      (* the tool axis this near axis 1 (MM):   *)
                                   (* the starts of GETEILT_STARTS           *)
{$WRITEABLECONST ON}

CONST
  CONT_AXIS1 = 1;   (* TLOESUNG.FREI: axis 1 free, axis 6 turns with it     *)
  CONT_WRIST = 2;   (* TLOESUNG.FREI: G5 = 0, only G4 + G6 determined        *)

TYPE
  TZIEL = RECORD                (* univariate.rs Target                     *)
    Z6 :TPOS_VEKTOR;            (* APPROACH VECTOR OF THE FLANGE (AXIS 6)    *)
    O5 :TPOS_VEKTOR;            (* P - L7*Z6 (MM)                            *)
    CZ :REAL;                   (* (Z6 X O5)_Z (MM)                          *)
  END;
  TZWEIG = RECORD               (* univariate.rs Branch: one shoulder branch *)
    P, PERR :REAL;              (* P_SIGMA = E+*E- AND ITS ERROR BOUND (MM^8)*)
    R2 :REAL;                   (* R^2: THE PHI BRANCHES ARE +-R            *)
    X0, Y0, XR, YR :REAL;       (* V = (X0 +- R*XR, Y0 +- R*YR) (MM)         *)
    C0, S0, CD, SD :REAL;       (* (C, S) = (C0, S0) +- LAM*R*(CD, SD)       *)
    ER :ARRAY [1..2] OF REAL;   (* E_R = (-SIN G1, COS G1): ITS X, Y         *)
    QN :REAL;                   (* ABS(Q_XY)*LAM (MM)                        *)
    RHO2 :REAL;                 (* RHO^2                                     *)
  END;
  TZWEIGE = ARRAY [1..2] OF TZWEIG;    (* SIGMA = +1, -1                     *)
  TKONFIG = RECORD              (* config.rs Config                         *)
    BACK, BELOW, WRIST_NEG :BOOLEAN;
    INDEX :INTEGER;             (* BRANCH INDEX AMONG EQUAL FLAGS            *)
  END;
  TLOESUNG = RECORD             (* all.rs Solution                          *)
    THETA :TGELENK;             (* G1..G6 (RAD), NORMALISED TO -PI..PI       *)
    KONFIG :TKONFIG;
    RESIDUUM :REAL;             (* FLANGE POSITION ERROR (MM)                *)
    FREI :INTEGER;              (* CONT_AXIS1/CONT_WRIST BITS OF ITS         *)
                                (* CONTINUUM, 0 WHEN ISOLATED                *)
  END;
  TLOESUNGEN = RECORD           (* all.rs Solutions                         *)
    LISTE :ARRAY [1..MAX_LOESUNGEN] OF TLOESUNG;   (* BY CONFIGURATION       *)
    LEN :INTEGER;
    EVALUATIONS :LONGINT;       (* NEWTON EVALUATIONS OF ALL CANDIDATES      *)
    UNSICHER :BOOLEAN;          (* AN INTERVAL STAYED UNDECIDED              *)
    KARTEN, TEILUNGEN, STARTS :LONGINT;
  END;

FUNCTION FMIN_R (A, B :REAL) :REAL;
FUNCTION TAN_R (X :REAL) :REAL;
FUNCTION ATAN_R (X :REAL) :REAL;
FUNCTION ZIEL_AUS (CONSTREF G :TTRAFO_GLOBAL; CONST F :THOMO_TRAMA) :TZIEL;
FUNCTION ZWEIGE (CONSTREF G :TTRAFO_GLOBAL; CONST TG :TZIEL; LAM, MU :REAL;
                 VAR BS :TZWEIGE) :BOOLEAN;
PROCEDURE H_WERT (CONSTREF G :TTRAFO_GLOBAL; CONST TG :TZIEL; LAM, MU :REAL;
                  VAR H, ERR :REAL);
FUNCTION ARM_WINKEL (CONST B :TZWEIG; LAM, PM :REAL) :TPOS_VEKTOR;
FUNCTION KONFIG_FLAGS (CONSTREF G :TTRAFO_GLOBAL; CONST TH :TGELENK; PM :REAL) :TKONFIG;
FUNCTION FLAG_BITS (CONST K :TKONFIG) :INTEGER;
FUNCTION KONFIG_BYTE (CONST K :TKONFIG) :INTEGER;
FUNCTION ALLE_LOESUNGEN (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                         CONST ALT :TGELENK; PM :REAL; VAR L :TLOESUNGEN) :INTEGER;
FUNCTION ACHSE1_VZ (CONST F :THOMO_TRAMA; VAR SIGMA :REAL) :BOOLEAN;
FUNCTION CLAMP_R (X, LO, HI :REAL) :REAL;

IMPLEMENTATION

USES MATH, T35_MATH;

{$WRITEABLECONST OFF}
CONST
  LOCAL_GROW :REAL = 1.25;     (* an undecided chart is enlarged by this     *)
                               (* before it is resampled                     *)
  REFINE_STEP :REAL = 1.1920928955078125E-07;  (* 2^-23 RAD OF G5: THE STEP  *)
                               (* OF THE DIFFERENCE QUOTIENT OF ZWEIG_VERFEINERN *)
  REFINE_HALF_C :REAL = 0.9999999999999982;    (* COS, SIN OF REFINE_STEP/2  *)
  REFINE_HALF_S :REAL = 5.960464477539059E-08;
  REFINE_MAX_RAD :REAL = 1.0E-3;   (* LARGEST SECANT STEP (RAD OF G5)        *)
  REFINE_STEPS = 3;                (* SECANT STEPS                           *)
{$WRITEABLECONST ON}

FUNCTION TAN_R (X :REAL) :REAL;
BEGIN
  TAN_R := LM_TAN (X);
END;

FUNCTION ATAN_R (X :REAL) :REAL;
BEGIN
  ATAN_R := LM_ATAN (X);
END;

(* Rust's f64::min: a NaN argument gives the other one                      *)
FUNCTION FMIN_R (A, B :REAL) :REAL;
BEGIN
  IF ISNAN (A) THEN FMIN_R := B
  ELSE IF ISNAN (B) THEN FMIN_R := A
  ELSE IF A <= B THEN FMIN_R := A
  ELSE FMIN_R := B;
END;

(*--------------------------------------------------------------------------*)
(* univariate.rs                                                            *)
(*--------------------------------------------------------------------------*)

FUNCTION ZIEL_AUS (CONSTREF G :TTRAFO_GLOBAL; CONST F :THOMO_TRAMA) :TZIEL;
VAR T :TZIEL;
BEGIN
  WITH G.ARM DO
  BEGIN
    T.Z6 := VEC3 (F.ORI.MAT[1,3], F.ORI.MAT[2,3], F.ORI.MAT[3,3]);
    T.O5 := VEC3 (F.POS.VEC[1] - L7*T.Z6.VEC[1],
                  F.POS.VEC[2] - L7*T.Z6.VEC[2],
                  F.POS.VEC[3] - L7*T.Z6.VEC[3]);
    T.CZ := T.Z6.VEC[1]*T.O5.VEC[2] - T.Z6.VEC[2]*T.O5.VEC[1];
  END;
  ZIEL_AUS := T;
END;

(* One shoulder branch SIGMA of ZWEIGE: everything but the signs of the     *)
(* in-plane components is shared (the arguments)                            *)
FUNCTION EIN_ZWEIG (CONSTREF G :TTRAFO_GLOBAL; CONST TG :TZIEL; SIGMA, LAM,
                    Z6R_, Z6Z, O5R_, RHO2, RHO, C5, TRC, R2, R2M, KAP, ERX, ERY,
                    QN :REAL) :TZWEIG;
VAR B :TZWEIG;
    Z6R, O5R, C0, S0, CD, SD, WR0, WZ0, X0, Y0, XR, YR, L2Q, E0, E1, XM, YM, U,
    VR, DE0, DE1, DR2, AE0, AE1, DIRECT, DIRECT_ERR, R, EP, EM, DE, PROD,
    PROD_ERR :REAL;
BEGIN
  WITH G.ARM DO
  BEGIN
    Z6R := SIGMA*Z6R_;
    O5R := SIGMA*O5R_;
    C0 := C5*Z6R/RHO2;
    S0 := C5*Z6Z/RHO2;
    CD := -Z6Z/RHO;
    SD := Z6R/RHO;
    WR0 := O5R + L6*Z6R*TRC;
    WZ0 := TG.O5.VEC[3] + L6*Z6Z*TRC;
    X0 := WR0 - L3 - L5*C0 + L4*S0;
    Y0 := WZ0 - L1 - L4*C0 - L5*S0;
    XR := KAP*CD + L4*LAM*SD;
    YR := KAP*SD - L4*LAM*CD;
    L2Q := L2*L2;
    E0 := X0*X0 + Y0*Y0 - L2Q + R2*(XR*XR + YR*YR);
    E1 := X0*XR + Y0*YR;
    (* ROUNDING-ERROR BOUNDS (FIRST ORDER, IN UNITS OF EPSILON *            *)
    (* BRANCH_ERR_ULPS): X0, Y0 SUM TERMS UP TO XM, YM; R^2 UP TO R2M       *)
    XM := ABS (O5R) + ABS (L6*Z6R*TRC) + L3 + ABS (L5*C0) + ABS (L4*S0);
    YM := ABS (TG.O5.VEC[3]) + ABS (L6*Z6Z*TRC) + L1 + ABS (L4*C0) + ABS (L5*S0);
  END;
  U := BRANCH_ERR_ULPS*EPSILON_D;
  VR := XR*XR + YR*YR;
  DE0 := U*(XM*XM + YM*YM + L2Q + (ABS (R2) + R2M)*VR);
  DE1 := U*(XM*ABS (XR) + YM*ABS (YR));
  DR2 := U*R2M;
  (* P = E0^2 - 4R^2*E1^2 = E+*E- WITH E+- = E0 +- 2R*E1: WHERE THE TWO TERMS *)
  (* NEARLY CANCEL THE PRODUCT OF THE PHI BRANCHES IS THE ACCURATE FORM       *)
  AE0 := ABS (E0);
  AE1 := ABS (E1);
  DIRECT := E0*E0 - 4.0*R2*E1*E1;
  DIRECT_ERR := 2.0*AE0*DE0 + 8.0*ABS (R2)*AE1*DE1 + 4.0*E1*E1*DR2
                + U*(E0*E0 + 4.0*ABS (R2)*E1*E1);
  B.P := DIRECT;
  B.PERR := DIRECT_ERR;
  IF R2 > 0.0 THEN
    BEGIN
      R := SQRT (R2);
      EP := E0 + 2.0*R*E1;
      EM := E0 - 2.0*R*E1;
      DE := DE0 + 2.0*R*DE1 + AE1*DR2/R;
      PROD := EP*EM;
      PROD_ERR := (ABS (EP) + ABS (EM))*DE + U*ABS (PROD);
      IF PROD_ERR < DIRECT_ERR THEN
        BEGIN
          B.P := PROD;
          B.PERR := PROD_ERR;
        END;
    END;
  B.R2 := R2;
  B.X0 := X0; B.Y0 := Y0; B.XR := XR; B.YR := YR;
  B.C0 := C0; B.S0 := S0; B.CD := CD; B.SD := SD;
  B.ER[1] := SIGMA*ERX;
  B.ER[2] := SIGMA*ERY;
  B.QN := QN;
  B.RHO2 := RHO2;
  EIN_ZWEIG := B;
END;

(* univariate.rs branches: both shoulder branches (SIGMA = +1, -1) at       *)
(* (LAM, MU); FALSE where the arm plane is undefined (Q on axis 1) or Z6 is *)
(* perpendicular to it                                                      *)
FUNCTION ZWEIGE (CONSTREF G :TTRAFO_GLOBAL; CONST TG :TZIEL; LAM, MU :REAL;
                 VAR BS :TZWEIGE) :BOOLEAN;
VAR QX, QY, QN, ERX, ERY, Z6R, Z6Z, K, RHO2, RHO, C5, TRC, R2, R2M, O5R, KAP :REAL;
BEGIN
  ZWEIGE := FALSE;
  WITH G.ARM, TG DO
  BEGIN
    QX := LAM*O5.VEC[1] + MU*L6*Z6.VEC[1];
    QY := LAM*O5.VEC[2] + MU*L6*Z6.VEC[2];
    QN := SQRT (QX*QX + QY*QY);
    IF NOT (QN > 0.0) THEN EXIT;
    ERX := QX/QN;
    ERY := QY/QN;
    Z6R := Z6.VEC[1]*ERX + Z6.VEC[2]*ERY;
    Z6Z := Z6.VEC[3];
    (* Z6*N1 = LAM*K WITHOUT CANCELLATION: Z6 X QH = LAM*Z6 X O5 *)
    K := CZ/QN;
    RHO2 := Z6R*Z6R + Z6Z*Z6Z;
    IF NOT (RHO2 > 0.0) THEN EXIT;
    RHO := SQRT (RHO2);
    C5 := LAM*LAM - MU*MU;
    (* T*(RHO^2 + COS G5) = LAM*MU*(2 - K^2): FINITE AT G5 = +-180 DEG *)
    TRC := LAM*MU*(2.0 - K*K)/RHO2;
    R2 := (4.0*MU*MU - K*K)/RHO2;
    R2M := (4.0*MU*MU + K*K)/RHO2;
    O5R := O5.VEC[1]*ERX + O5.VEC[2]*ERY;
    KAP := L6*MU - L5*LAM;
  END;
  BS[1] := EIN_ZWEIG (G, TG, 1.0, LAM, Z6R, Z6Z, O5R, RHO2, RHO, C5, TRC, R2, R2M, KAP,
                      ERX, ERY, QN);
  BS[2] := EIN_ZWEIG (G, TG, -1.0, LAM, Z6R, Z6Z, O5R, RHO2, RHO, C5, TRC, R2, R2M, KAP,
                      ERX, ERY, QN);
  ZWEIGE := TRUE;
END;

(* univariate.rs h_value: H = D^2*P+*P- at (LAM, MU) and its error bound;   *)
(* 0 with bound 0 where a branch is undefined (D vanishes there, so does H) *)
PROCEDURE H_WERT (CONSTREF G :TTRAFO_GLOBAL; CONST TG :TZIEL; LAM, MU :REAL;
                  VAR H, ERR :REAL);
VAR BS :TZWEIGE;
    D, D2, QM, U, REL_D2 :REAL;
BEGIN
  IF NOT ZWEIGE (G, TG, LAM, MU, BS) THEN
    BEGIN
      H := 0.0;
      ERR := 0.0;
      EXIT;
    END;
  D := BS[1].QN*BS[1].QN*BS[1].RHO2;
  D2 := D*D;
  H := D2*BS[1].P*BS[2].P;
  (* D = ABS(QH_XY)^2*RHO^2: ABS(QH_XY) SUMS TERMS UP TO QM *)
  WITH TG DO
    QM := ABS (LAM)*SQRT (O5.VEC[1]*O5.VEC[1] + O5.VEC[2]*O5.VEC[2])
          + ABS (MU)*G.ARM.L6*SQRT (Z6.VEC[1]*Z6.VEC[1] + Z6.VEC[2]*Z6.VEC[2]);
  U := BRANCH_ERR_ULPS*EPSILON_D;
  REL_D2 := 2.0*U*(2.0*QM/BS[1].QN + 1.0);
  ERR := D2*(ABS (BS[2].P)*BS[1].PERR + ABS (BS[1].P)*BS[2].PERR) + REL_D2*ABS (H);
END;

(* The signed R of the PHI branch PM (+-1), R^2 clipped at 0                *)
FUNCTION R_VON (CONST B :TZWEIG; PM :REAL) :REAL;
BEGIN
  R_VON := PM*SQRT (FMAX_R (B.R2, 0.0));
END;

(* univariate.rs phi_residual: E = ABS(V)^2 - L2^2 and its scale            *)
PROCEDURE PHI_RESIDUUM (CONSTREF G :TTRAFO_GLOBAL; CONST B :TZWEIG; PM :REAL;
                        VAR E, EMAG :REAL);
VAR R, X, Y, L2Q :REAL;
BEGIN
  R := R_VON (B, PM);
  X := B.X0 + R*B.XR;
  Y := B.Y0 + R*B.YR;
  L2Q := G.ARM.L2*G.ARM.L2;
  E := X*X + Y*Y - L2Q;
  EMAG := X*X + Y*Y + L2Q;
END;

(* univariate.rs wrist_distance2: squared distance of W from axis 2 (MM^2)  *)
FUNCTION HW_ABSTAND2 (CONSTREF G :TTRAFO_GLOBAL; CONST B :TZWEIG; LAM, PM :REAL) :REAL;
VAR R, C, S, X, Y :REAL;
BEGIN
  WITH G.ARM DO
  BEGIN
    R := R_VON (B, PM);
    C := B.C0 + LAM*R*B.CD;
    S := B.S0 + LAM*R*B.SD;
    X := B.X0 + R*B.XR + L5*C - L4*S;
    Y := B.Y0 + R*B.YR + L4*C + L5*S;
    HW_ABSTAND2 := X*X + Y*Y;
  END;
END;

(* univariate.rs arm_angles: G1..G3 (RAD) of the PHI branch PM of B         *)
FUNCTION ARM_WINKEL (CONST B :TZWEIG; LAM, PM :REAL) :TPOS_VEKTOR;
VAR R, X, Y, C, S, T1, T2 :REAL;
BEGIN
  R := R_VON (B, PM);
  X := B.X0 + R*B.XR;
  Y := B.Y0 + R*B.YR;
  C := B.C0 + LAM*R*B.CD;
  S := B.S0 + LAM*R*B.SD;
  T1 := ATAN2_R (-B.ER[1], B.ER[2]);
  (* V = L2*(-SIN G2, COS G2); Z3 = COS(G2+G3)*E_R + SIN(G2+G3)*E_Z *)
  T2 := ATAN2_R (-X, Y);
  ARM_WINKEL := VEC3 (T1, T2, ATAN2_R (S, C) - T2);
END;

(*--------------------------------------------------------------------------*)
(* config.rs                                                                *)
(*--------------------------------------------------------------------------*)

FUNCTION KONFIG_FLAGS (CONSTREF G :TTRAFO_GLOBAL; CONST TH :TGELENK; PM :REAL) :TKONFIG;
VAR A :TSC123;
    RHO, S3, C3, T5 :REAL;
    K :TKONFIG;
BEGIN
  WITH G.ARM DO
  BEGIN
    A := SC123 (TH[1], TH[2], TH[3]);
    RHO := L3 - L2*A.S2 - L4*A.S23 + L5*A.C23;
    S3 := SIN_R (TH[3]);
    C3 := COS_R (TH[3]);
    T5 := NORMALISE (PM*TH[5]);
    K.BACK := RHO < 0.0;
    K.BELOW := C3*L5 - S3*L4 < 0.0;
    K.WRIST_NEG := T5 < 0.0;
    K.INDEX := 0;
  END;
  KONFIG_FLAGS := K;
END;

FUNCTION FLAG_BITS (CONST K :TKONFIG) :INTEGER;
VAR B :INTEGER;
BEGIN
  B := 0;
  IF K.BACK THEN B := B + CFG_BACK;
  IF K.BELOW THEN B := B + CFG_BELOW;
  IF K.WRIST_NEG THEN B := B + CFG_WRIST_NEG;
  FLAG_BITS := B;
END;

FUNCTION KONFIG_BYTE (CONST K :TKONFIG) :INTEGER;
VAR I :INTEGER;
BEGIN
  I := K.INDEX;
  IF I > CFG_INDEX_MAX THEN I := CFG_INDEX_MAX;
  KONFIG_BYTE := FLAG_BITS (K) + I*8;    (* INDEX SHL CFG_INDEX_SHIFT *)
END;

(*--------------------------------------------------------------------------*)
(* all.rs                                                                   *)
(*--------------------------------------------------------------------------*)

TYPE
  TKANDIDAT = RECORD LAM, MU :REAL; END;      (* a G5 to try                 *)
  TKANDIDATEN = RECORD
    LISTE :ARRAY [1..MAX_KANDIDATEN] OF TKANDIDAT;
    LEN :INTEGER;
  END;
  TKARTE = RECORD              (* Chart: G5 = C + 2*ATAN(TAU*S), S IN -1..1  *)
    CC, SC :REAL;              (* COS, SIN OF C/2                           *)
    TAU :REAL;
    LEVEL :INTEGER;
  END;

FUNCTION KARTE_NEU (C, HALF_WIDTH :REAL; LEVEL :INTEGER) :TKARTE;
VAR K :TKARTE;
BEGIN
  K.SC := SIN_R (0.5*C);
  K.CC := COS_R (0.5*C);
  K.TAU := TAN_R (0.5*HALF_WIDTH);
  K.LEVEL := LEVEL;
  KARTE_NEU := K;
END;

(* Chart::at: half-angle coordinates of S, and (1 + TAU^2*S^2)^(1/2)        *)
PROCEDURE KARTE_BEI (CONST K :TKARTE; S :REAL; VAR LAM, MU, N :REAL);
VAR U :REAL;
BEGIN
  U := K.TAU*S;
  N := SQRT (1.0 + U*U);
  LAM := (K.CC - K.SC*U)/N;
  MU := (K.SC + K.CC*U)/N;
END;

(* Chart::theta: G5 of S (RAD), unnormalised                                *)
FUNCTION KARTE_THETA (CONST K :TKARTE; S :REAL) :REAL;
BEGIN
  KARTE_THETA := 2.0*ATAN2_R (K.SC, K.CC) + 2.0*ATAN_R (K.TAU*S);
END;

(* Appends the candidate of S on chart K; FALSE when the capacity is        *)
(* exhausted (code 6; never seen)                                           *)
FUNCTION ANHAENGEN (VAR C :TKANDIDATEN; CONST K :TKARTE; S :REAL) :BOOLEAN;
VAR N :REAL;
BEGIN
  ANHAENGEN := FALSE;
  IF C.LEN = MAX_KANDIDATEN THEN EXIT;
  INC (C.LEN);
  KARTE_BEI (K, S, C.LISTE[C.LEN].LAM, C.LISTE[C.LEN].MU, N);
  ANHAENGEN := TRUE;
END;

(* Solutions::insert: S unless one already there has the same G1..G3 and   *)
(* G5 within MERGE_TOL_RAD (then the one with the smaller residual stays).  *)
(* Those fix G4 and G6 through the orientation, which near G5 = 0 fixes     *)
(* them only to about 1E-9/ABS(SIN G5) each: they are not compared. The    *)
(* wrist-flip pair (G4 + PI, -G5, G6 + PI) just beside G5 = 0 passes that  *)
(* test too but is two solutions: G5 of opposite signs merge only where a   *)
(* side is flagged CONT_WRIST (one member of one continuum).                *)
PROCEDURE EINFUEGEN (VAR L :TLOESUNGEN; CONST S :TLOESUNG);
CONST VERGLICHEN :ARRAY [1..4] OF INTEGER = (1, 2, 3, 5);
VAR K, I, FREI :INTEGER;
    D :REAL;
    FLIP_PAAR :BOOLEAN;
BEGIN
  FOR K := 1 TO L.LEN DO
  BEGIN
    D := 0.0;
    FOR I := 1 TO 4 DO
      D := FMAX_R (D, ANG_DIST (L.LISTE[K].THETA[VERGLICHEN[I]], S.THETA[VERGLICHEN[I]]));
    FLIP_PAAR := (L.LISTE[K].THETA[5] * S.THETA[5] < 0.0)
                 AND (((L.LISTE[K].FREI OR S.FREI) AND CONT_WRIST) = 0);
    IF (D <= MERGE_TOL_RAD) AND NOT FLIP_PAAR THEN
      BEGIN
        (* THE MERGED ONE KEEPS EVERY CONTINUUM FLAG *)
        FREI := L.LISTE[K].FREI OR S.FREI;
        IF S.RESIDUUM < L.LISTE[K].RESIDUUM THEN L.LISTE[K] := S;
        L.LISTE[K].FREI := FREI;
        EXIT;
      END;
  END;
  IF L.LEN < MAX_LOESUNGEN THEN
    BEGIN
      INC (L.LEN);
      L.LISTE[L.LEN] := S;
    END;
END;

(* all.rs refine_theta5: refines a root of the shoulder branch K on the     *)
(* exact P_SIGMA by secant steps from the polynomial's root (accurate to    *)
(* its coefficients), keeping a step only when it lowers ABS(P_SIGMA);      *)
(* LAM, MU and B are updated in place                                       *)
PROCEDURE ZWEIG_VERFEINERN (CONSTREF G :TTRAFO_GLOBAL; CONST TG :TZIEL; K :INTEGER;
                            VAR LAM, MU :REAL; VAR B :TZWEIG);
VAR BH, BN :TZWEIGE;
    D, H, C, S, LN, MN :REAL;
    I :INTEGER;
BEGIN
  FOR I := 1 TO REFINE_STEPS DO
  BEGIN
    C := REFINE_HALF_C;
    S := REFINE_HALF_S;
    IF NOT ZWEIGE (G, TG, LAM*C - MU*S, MU*C + LAM*S, BH) THEN EXIT;
    D := -B.P*REFINE_STEP/(BH[K].P - B.P);
    IF NOT (ABS (D) < REFINE_MAX_RAD) THEN EXIT;
    (* TURN THE HALF-ANGLE BY D/2 (ABS(D/2) < 5E-4: THREE TAYLOR TERMS ARE EXACT) *)
    H := 0.5*D;
    C := 1.0 - 0.5*H*H;
    S := H - H*H*H/6.0;
    LN := LAM*C - MU*S;
    MN := MU*C + LAM*S;
    IF NOT ZWEIGE (G, TG, LN, MN, BN) THEN EXIT;
    IF NOT (ABS (BN[K].P) < ABS (B.P)) THEN EXIT;
    LAM := LN;
    MU := MN;
    B := BN[K];
  END;
END;

(* Rust's f64::clamp for LO <= HI: a NaN argument stays NaN               *)
FUNCTION CLAMP_R (X, LO, HI :REAL) :REAL;
BEGIN
  IF X < LO THEN CLAMP_R := LO
  ELSE IF X > HI THEN CLAMP_R := HI
  ELSE CLAMP_R := X;
END;

(* all.rs polish_start: Newton from the arm angles Q (RAD) on the problem   *)
(* P; a converged solution goes into L, flagged CONT_WRIST at G5 = 0       *)
PROCEDURE START_POLIEREN (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                          CONST Q :TPOS_VEKTOR; FREI :INTEGER; VAR L :TLOESUNGEN;
                          VAR SCHULTER_SINGULAER :BOOLEAN);
VAR RC, I :INTEGER;
    SC :TSC123;
    LS :TIK_LOESUNG;
    S :TLOESUNG;
BEGIN
  (* ik/newton.rs newton_from *)
  SC := SC123 (Q.VEC[1], Q.VEC[2], Q.VEC[3]);
  RC := NEWTON (G, P, Q, SC, AUSWERTUNG (G, P, SC), G.MAX_ITER, LS);
  INC (L.STARTS);
  IF RC = TE_OK THEN L.EVALUATIONS := L.EVALUATIONS + LS.ITER
  ELSE L.EVALUATIONS := L.EVALUATIONS + G.MAX_ITER;
  IF RC = TE_OK THEN
    BEGIN
      FOR I := 1 TO 6 DO
        S.THETA[I] := NORMALISE (LS.GEL[I]);
      S.KONFIG.BACK := FALSE;
      S.KONFIG.BELOW := FALSE;
      S.KONFIG.WRIST_NEG := FALSE;
      S.KONFIG.INDEX := 0;
      S.RESIDUUM := LS.FEHLER;
      S.FREI := FREI;
      IF ABS (LS.S5) <= G.EPS_WRIST THEN S.FREI := S.FREI OR CONT_WRIST;
      EINFUEGEN (L, S);
    END
  ELSE IF RC = TE_GELENK_2 THEN SCHULTER_SINGULAER := TRUE;
END;

(* all.rs polish_candidate: the branches vanishing at C, G1..G3 from each,  *)
(* polished by Newton with the wrist flip held at the sign of SIN G5 (near  *)
(* G5 = 0 and +-180 degrees from the root refined on the exact branch       *)
(* product, ZWEIG_VERFEINERN); converged ones go into L                     *)
PROCEDURE POLIEREN (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                    CONST ALT :TGELENK; CONST TG :TZIEL; CONST C :TKANDIDAT;
                    VAR L :TLOESUNGEN; VAR SCHULTER_SINGULAER :BOOLEAN);
VAR BS :TZWEIGE;
    REL :ARRAY [1..4] OF REAL;           (* tries: relative residual,       *)
    ZW :ARRAY [1..4] OF INTEGER;         (* shoulder branch,                *)
    PHI :ARRAY [1..4] OF REAL;           (* PHI branch                      *)
    N, K, T :INTEGER;
    PM_PHI, E, EMAG, BEST, S5, LAM, MU :REAL;
    B :TZWEIG;
    MIT_VZ :BOOLEAN;
    VZ :REAL;
    P :TIK;
    Q :TPOS_VEKTOR;
BEGIN
  IF NOT ZWEIGE (G, TG, C.LAM, C.MU, BS) THEN EXIT;
  N := 0;
  FOR K := 1 TO 2 DO
  BEGIN
    PM_PHI := 1.0;
    FOR T := 1 TO 2 DO
    BEGIN
      IF NOT ((BS[K].R2 <= 0.0) AND (PM_PHI < 0.0)) THEN   (* BOTH PHI BRANCHES *)
        BEGIN                                             (* MEET AT R = 0     *)
          PHI_RESIDUUM (G, BS[K], PM_PHI, E, EMAG);
          INC (N);
          REL[N] := ABS (E)/EMAG;
          ZW[N] := K;
          PHI[N] := PM_PHI;
        END;
      PM_PHI := -1.0;
    END;
  END;
  BEST := INFINITY;
  FOR T := 1 TO N DO
    BEST := FMIN_R (BEST, REL[T]);
  S5 := 2.0*C.LAM*C.MU;
  MIT_VZ := TRUE;
  IF S5 > 0.0 THEN VZ := 1.0
  ELSE IF S5 < 0.0 THEN VZ := -1.0
  ELSE
    BEGIN
      MIT_VZ := FALSE;
      VZ := 0.0;
    END;
  P := IK_PROBLEM (ZIEL, ALT, MIT_VZ, VZ);
  FOR T := 1 TO N DO
  BEGIN
    IF NOT ((REL[T] <= BRANCH_REL_TOL) OR (REL[T] = BEST)) THEN CONTINUE;
    (* NEAR G5 = 0 AND +-180 DEG THE POSITION RESIDUAL IN G1..G3 IS STEEP (G4 IS *)
    (* POORLY FIXED BY THE ORIENTATION THERE): START FROM THE ROOT REFINED TO  *)
    (* DOUBLE PRECISION ON THE EXACT BRANCH PRODUCT                             *)
    LAM := C.LAM;
    MU := C.MU;
    B := BS[ZW[T]];
    IF ABS (S5) < STEEP_SIN5 THEN ZWEIG_VERFEINERN (G, TG, ZW[T], LAM, MU, B);
    Q := ARM_WINKEL (B, LAM, PHI[T]);
    START_POLIEREN (G, P, Q, 0, L, SCHULTER_SINGULAER);
  END;
END;

(* all.rs label: the flags with the machine's sign of axis 5, the order by  *)
(* (flags, G5, G1), then the branch indices                                 *)
PROCEDURE BESCHRIFTEN (CONSTREF G :TTRAFO_GLOBAL; PM :REAL; VAR L :TLOESUNGEN);
VAR I, J, K :INTEGER;
    T :TLOESUNG;

  FUNCTION VOR (CONST A, B :TLOESUNG) :BOOLEAN;   (* key(A) < key(B) *)
  VAR FA, FB :INTEGER;
  BEGIN
    FA := FLAG_BITS (A.KONFIG);
    FB := FLAG_BITS (B.KONFIG);
    IF FA <> FB THEN VOR := FA < FB
    ELSE IF A.THETA[5] <> B.THETA[5] THEN VOR := A.THETA[5] < B.THETA[5]
    ELSE VOR := A.THETA[1] < B.THETA[1];
  END;

BEGIN
  FOR I := 1 TO L.LEN DO
    L.LISTE[I].KONFIG := KONFIG_FLAGS (G, L.LISTE[I].THETA, PM);
  (* INSERTION SORT (AT MOST 16) *)
  FOR I := 2 TO L.LEN DO
  BEGIN
    J := I;
    WHILE (J > 1) AND VOR (L.LISTE[J], L.LISTE[J - 1]) DO
    BEGIN
      T := L.LISTE[J];
      L.LISTE[J] := L.LISTE[J - 1];
      L.LISTE[J - 1] := T;
      DEC (J);
    END;
  END;
  FOR I := 1 TO L.LEN DO
  BEGIN
    K := 0;
    FOR J := 1 TO I - 1 DO
      IF FLAG_BITS (L.LISTE[J].KONFIG) = FLAG_BITS (L.LISTE[I].KONFIG) THEN INC (K);
    L.LISTE[I].KONFIG.INDEX := K;
  END;
END;

(* all.rs classify_empty: code 3 when every wrist point the orientation     *)
(* allows (sampled over G5 and the branches) lies nearer axis 2 than        *)
(* ABS(L2 - L56), code 2 otherwise                                          *)
FUNCTION LEER_KLASSIFIZIEREN (CONSTREF G :TTRAFO_GLOBAL; CONST TG :TZIEL) :INTEGER;
VAR INNER, INNER2, TH, LAM, MU, PM_PHI :REAL;
    BS :TZWEIGE;
    J, K, T :INTEGER;
BEGIN
  INNER := G.ARM.L2 - G.L56;
  INNER2 := INNER*INNER;
  FOR J := 0 TO 47 DO
  BEGIN
    TH := -PI_D + (J + 0.5)*(TAU_D/48.0);
    MU := SIN_R (0.5*TH);
    LAM := COS_R (0.5*TH);
    IF NOT ZWEIGE (G, TG, LAM, MU, BS) THEN CONTINUE;
    FOR K := 1 TO 2 DO
      IF BS[K].R2 >= 0.0 THEN
        BEGIN
          PM_PHI := 1.0;
          FOR T := 1 TO 2 DO
          BEGIN
            IF NOT (HW_ABSTAND2 (G, BS[K], LAM, PM_PHI) < INNER2) THEN
              BEGIN
                LEER_KLASSIFIZIEREN := TE_AUSSER_REICHW;
                EXIT;
              END;
            PM_PHI := -1.0;
          END;
        END;
  END;
  LEER_KLASSIFIZIEREN := TE_INNERE_GRENZE;
END;

(*--------------------------------------------------------------------------*)
(* ik/continuum.rs: the continua of solutions on the singular sets         *)
(*--------------------------------------------------------------------------*)

(* axis1_sign: TRUE with SIGMA = Z6.Z0 (+-1) when the flange frame F lies   *)
(* on the axis-1 set (Z6 vertical, the flange on axis 1): axis 1 free      *)
FUNCTION ACHSE1_VZ (CONST F :THOMO_TRAMA; VAR SIGMA :REAL) :BOOLEAN;
VAR RHO, TILT :REAL;
BEGIN
  RHO := SQRT (F.POS.VEC[1]*F.POS.VEC[1] + F.POS.VEC[2]*F.POS.VEC[2]);
  TILT := SQRT (F.ORI.MAT[1,3]*F.ORI.MAT[1,3] + F.ORI.MAT[2,3]*F.ORI.MAT[2,3]);
  IF (RHO <= SET_AXIS1_MM) AND (TILT <= SET_AXIS1_TILT)
  THEN
    BEGIN
      IF F.ORI.MAT[3,3] > 0.0 THEN SIGMA := 1.0 ELSE SIGMA := -1.0;
      ACHSE1_VZ := TRUE;
    END
  ELSE
    BEGIN
      SIGMA := 0.0;
      ACHSE1_VZ := FALSE;
    END;
END;

TYPE
  TSCHLUSS = RECORD             (* close_arm: N OF (PSI, G2) ARE VALID       *)
    PSI, T2 :ARRAY [1..2] OF REAL;
    N :INTEGER;
  END;

(* close_arm: the PSI (RAD) at which the upper arm L2*(SIN G2, COS G2) =    *)
(* (A0, B0) + ROT(-PSI)*(M, K) closes, by the law of cosines, with their G2 *)
(* (a double root counts once). Returns 0, or 1 beyond reach, 2 when one   *)
(* circle lies inside the other                                             *)
FUNCTION ARM_SCHLIESSEN (CONSTREF G :TTRAFO_GLOBAL; A0, B0, M, K :REAL;
                         VAR R :TSCHLUSS) :INTEGER;
VAR RF, D, KAPPA, GAMMA, BETA, W, PM_ROOT, PSI, S, C, AA, BB, L2 :REAL;
    T :INTEGER;
BEGIN
  R.N := 0;
  L2 := G.ARM.L2;
  RF := SQRT (M*M + K*K);
  D := SQRT (A0*A0 + B0*B0);
  IF NOT ((D > 0.0) AND (RF > 0.0)) THEN
    BEGIN
      ARM_SCHLIESSEN := 2;
      EXIT;
    END;
  KAPPA := (L2*L2 - D*D - RF*RF)/(2.0*RF*D);
  IF KAPPA < -1.0 - G.EPS_AUSGESTRECKT THEN
    BEGIN
      IF D > RF THEN ARM_SCHLIESSEN := 1 ELSE ARM_SCHLIESSEN := 2;
      EXIT;
    END;
  IF NOT (KAPPA <= 1.0 + G.EPS_EINGEKLAFFT) THEN
    BEGIN
      ARM_SCHLIESSEN := 2;
      EXIT;
    END;
  KAPPA := CLAMP_R (KAPPA, -1.0, 1.0);
  GAMMA := ATAN2_R (B0, A0);
  BETA := ATAN2_R (K, M);
  W := ATAN2_R (SQRT (1.0 - KAPPA*KAPPA), KAPPA);
  PM_ROOT := 1.0;
  FOR T := 1 TO 2 DO
  BEGIN
    IF NOT ((W = 0.0) AND (PM_ROOT < 0.0)) THEN
      BEGIN
        PSI := BETA - (GAMMA + PM_ROOT*W);
        S := SIN_R (PSI);
        C := COS_R (PSI);
        AA := A0 + K*S + M*C;
        BB := B0 + K*C - M*S;
        INC (R.N);
        R.PSI[R.N] := PSI;
        R.T2[R.N] := ATAN2_R (AA, BB);
      END;
    PM_ROOT := -1.0;
  END;
  ARM_SCHLIESSEN := 0;
END;

(* near_axis1_sign: TRUE with SIGMA when ZIEL lies beside the axis-1 set:   *)
(* Z6 within NEAR_AXIS1_TILT of vertical, the flange farther than           *)
(* SET_AXIS1_MM but at most NEAR_AXIS1_MM from axis 1                       *)
FUNCTION ACHSE1_NAH_VZ (CONST F :THOMO_TRAMA; VAR SIGMA :REAL) :BOOLEAN;
VAR RHO, TILT :REAL;
BEGIN
  RHO := SQRT (F.POS.VEC[1]*F.POS.VEC[1] + F.POS.VEC[2]*F.POS.VEC[2]);
  TILT := SQRT (F.ORI.MAT[1,3]*F.ORI.MAT[1,3] + F.ORI.MAT[2,3]*F.ORI.MAT[2,3]);
  IF (RHO > SET_AXIS1_MM) AND (RHO <= NEAR_AXIS1_MM) AND (TILT <= NEAR_AXIS1_TILT)
  THEN
    BEGIN
      IF F.ORI.MAT[3,3] > 0.0 THEN SIGMA := 1.0 ELSE SIGMA := -1.0;
      ACHSE1_NAH_VZ := TRUE;
    END
  ELSE
    BEGIN
      SIGMA := 0.0;
      ACHSE1_NAH_VZ := FALSE;
    END;
END;

(* solve_axis1: every solution of a flange pose ZIEL on the axis-1 set      *)
(* (SIGMA, NEAR false), G1 held at its old value ALT[1], each one member of *)
(* its continuum flagged CONT_AXIS1 (and CONT_WRIST at G5 = 0); or beside   *)
(* it (NEAR): G1 turning the arm's plane through the flange, front and      *)
(* back, each solution isolated. Returns 0, or 2, 3 (no branch reaches), 4  *)
(* (W on axis 2), 6 (no root polished)                                      *)
FUNCTION LOESEN_ACHSE1 (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                        CONST ALT :TGELENK; PM, SIGMA :REAL; NEAR :BOOLEAN;
                        VAR L :TLOESUNGEN) :INTEGER;
VAR H, FP, K, A0, B0, C, T3, X, Y, RHO :REAL;
    F, J, RC, SEITE, NSEITEN, CONT :INTEGER;
    FAR, SCHULTER_SINGULAER, MIT_VZ :BOOLEAN;
    ROOTS :LONGINT;
    R :TSCHLUSS;
    VZ :REAL;
    P :TIK;
    S_T1, S_RHO :ARRAY [1..2] OF REAL;
BEGIN
  H := ZIEL.POS.VEC[3];
  FAR := FALSE;
  ROOTS := 0;
  SCHULTER_SINGULAER := FALSE;
  X := ZIEL.POS.VEC[1];
  Y := ZIEL.POS.VEC[2];
  RHO := SQRT (X*X + Y*Y);
  IF NEAR THEN
    BEGIN
      S_T1[1] := ATAN2_R (-X, Y);
      S_RHO[1] := RHO;
      S_T1[2] := ATAN2_R (X, -Y);
      S_RHO[2] := -RHO;
      NSEITEN := 2;
      CONT := 0;
    END
  ELSE
    BEGIN
      S_T1[1] := ALT[1];
      S_RHO[1] := 0.0;
      NSEITEN := 1;
      CONT := CONT_AXIS1;
    END;
  FOR SEITE := 1 TO NSEITEN DO
  BEGIN
  FP := 1.0;
  FOR F := 1 TO 2 DO
  BEGIN
    WITH G.ARM DO
    BEGIN
      K := L6*FP*SIGMA - L4;
      A0 := L3 - L6*FP - S_RHO[SEITE];
      B0 := H - L7*SIGMA - L1;
      RC := ARM_SCHLIESSEN (G, A0, B0, L5, K, R);
    END;
    IF RC <> 0 THEN
      BEGIN
        IF RC = 1 THEN FAR := TRUE;
      END
    ELSE
      FOR J := 1 TO R.N DO
      BEGIN
        INC (ROOTS);
        T3 := R.PSI[J] - R.T2[J];
        C := COS_R (R.PSI[J]);
        (* SIN G5 = F*ABS(COS PSI) WITH F' = F*SIGN(COS PSI): THE FLIP IS  *)
        (* FP*SIGN(COS PSI)                                                *)
        MIT_VZ := TRUE;
        IF ABS (C) <= G.EPS_WRIST THEN
          BEGIN
            MIT_VZ := FALSE;
            VZ := 0.0;
          END
        ELSE IF C > 0.0 THEN VZ := FP
        ELSE VZ := -FP;
        P := IK_PROBLEM (ZIEL, ALT, MIT_VZ, VZ);
        START_POLIEREN (G, P, VEC3 (S_T1[SEITE], R.T2[J], T3), CONT, L,
                        SCHULTER_SINGULAER);
      END;
    FP := -1.0;
  END;
  END;
  IF SCHULTER_SINGULAER THEN LOESEN_ACHSE1 := TE_GELENK_2
  ELSE IF L.LEN = 0 THEN
    BEGIN
      IF ROOTS > 0 THEN LOESEN_ACHSE1 := TE_KEINE_KONV
      ELSE IF FAR THEN LOESEN_ACHSE1 := TE_AUSSER_REICHW
      ELSE LOESEN_ACHSE1 := TE_INNERE_GRENZE;
    END
  ELSE
    BEGIN
      BESCHRIFTEN (G, PM, L);
      LOESEN_ACHSE1 := TE_OK;
    END;
END;

TYPE
  TSTARTS8 = RECORD             (* shared_theta5_starts: N STARTS           *)
    Q :ARRAY [1..8] OF TPOS_VEKTOR;
    MIT_VZ :ARRAY [1..8] OF BOOLEAN;
    VZ :ARRAY [1..8] OF REAL;
    N :INTEGER;
  END;

(* shared_theta5_starts: where the tool axis (Z6 through O5) meets axis 1   *)
(* at X = O5 + LAM*Z6, two solutions share G2, G3 and G5 (L6*TAN(G5/2) =    *)
(* LAM) and differ in G1, a root of H that its isolation cannot see (every  *)
(* pose with G5 = 0 has one). The Newton starts (G1, G2, G3, flip) when the *)
(* lines are within SHARED_LINE_MM                                          *)
PROCEDURE GETEILT_STARTS (CONSTREF G :TTRAFO_GLOBAL; CONST Z6, O5 :TPOS_VEKTOR;
                          VAR ST :TSTARTS8);
VAR ZXY2, ZXY, CZ, LAM, XZ, TAU, C5, LT, BETA, S, C, V, A, T1 :REAL;
    MIT_VZ :BOOLEAN;
    VZ :REAL;
    R :TSCHLUSS;
    J, T :INTEGER;
BEGIN
  ST.N := 0;
  ZXY2 := Z6.VEC[1]*Z6.VEC[1] + Z6.VEC[2]*Z6.VEC[2];
  IF (NOT (ZXY2 > SET_AXIS1_TILT*SET_AXIS1_TILT)) OR (G.ARM.L6 = 0.0) THEN EXIT;
  ZXY := SQRT (ZXY2);
  CZ := Z6.VEC[1]*O5.VEC[2] - Z6.VEC[2]*O5.VEC[1];
  IF NOT (ABS (CZ)/ZXY <= SHARED_LINE_MM) THEN EXIT;
  LAM := -(O5.VEC[1]*Z6.VEC[1] + O5.VEC[2]*Z6.VEC[2])/ZXY2;
  XZ := O5.VEC[3] + LAM*Z6.VEC[3];
  TAU := LAM/G.ARM.L6;
  C5 := (1.0 - TAU*TAU)/(1.0 + TAU*TAU);
  MIT_VZ := TRUE;
  IF TAU > 0.0 THEN VZ := 1.0
  ELSE IF TAU < 0.0 THEN VZ := -1.0
  ELSE
    BEGIN
      MIT_VZ := FALSE;
      VZ := 0.0;
    END;
  WITH G.ARM DO
  BEGIN
    LT := L6*TAU;
    IF ARM_SCHLIESSEN (G, L3, XZ - L1, L5 - LT, -L4, R) <> 0 THEN EXIT;
  END;
  (* Z3.Z6 = COS PSI*(-S1*Z6X + C1*Z6Y) + SIN PSI*Z6Z, AND -S1*Z6X + C1*Z6Y *)
  (* = ABS(Z6XY)*SIN(BETA - G1)                                             *)
  BETA := ATAN2_R (Z6.VEC[2], Z6.VEC[1]);
  FOR J := 1 TO R.N DO
  BEGIN
    S := SIN_R (R.PSI[J]);
    C := COS_R (R.PSI[J]);
    IF ABS (C) <= G.EPS_WRIST THEN CONTINUE;
    V := CLAMP_R ((C5 - S*Z6.VEC[3])/(C*ZXY), -1.0, 1.0);
    A := ATAN2_R (V, SQRT (1.0 - V*V));
    FOR T := 1 TO 2 DO
    BEGIN
      IF T = 1 THEN T1 := BETA - A ELSE T1 := BETA - PI_D + A;
      INC (ST.N);
      ST.Q[ST.N] := VEC3 (T1, R.T2[J], R.PSI[J] - R.T2[J]);
      ST.MIT_VZ[ST.N] := MIT_VZ;
      ST.VZ[ST.N] := VZ;
    END;
  END;
END;

(* all.rs solve_all: every solution of the flange frame ZIEL (robot-foot    *)
(* frame). ALT (old G1..G6, RAD) only fixes G4 where G5 = 0 leaves it free; *)
(* PM is PM_1. Returns 0 with L, or code 2 or 3 (no solution), 4 (W on      *)
(* axis 2), 6 (roots found but none polished, or a capacity exhausted).     *)
FUNCTION ALLE_LOESUNGEN (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                         CONST ALT :TGELENK; PM :REAL; VAR L :TLOESUNGEN) :INTEGER;
LABEL 99;
VAR TG :TZIEL;
    CANDS :TKANDIDATEN;
    KARTEN :ARRAY [1..MAX_KARTEN] OF TKARTE;
    NKARTE, NEXT, J, K, I, CODE :INTEGER;
    V, ERR, B :TBERN;
    KOEF :ARRAY [0..1] OF TBERN;
    KOEF_BOUND :ARRAY [0..1] OF REAL;
    BOUND, LAM, MU, N, W, A, BB, HALF :REAL;
    CH :TKARTE;
    ST :TSTUECKE;
    CERTIFIED :LONGINT;
    SCHULTER_SINGULAER :BOOLEAN;
    SIGMA :REAL;
    ST8 :TSTARTS8;
    P :TIK;
BEGIN
  L.LEN := 0;
  L.EVALUATIONS := 0;
  L.UNSICHER := FALSE;
  L.KARTEN := 0;
  L.TEILUNGEN := 0;
  L.STARTS := 0;
  IF AUSSER_REICHWEITE (G, ZIEL) THEN
    BEGIN
      CODE := TE_AUSSER_REICHW;
      GOTO 99;
    END;
  IF ACHSE1_VZ (ZIEL, SIGMA) THEN
    BEGIN
      CODE := LOESEN_ACHSE1 (G, ZIEL, ALT, PM, SIGMA, FALSE, L);
      GOTO 99;
    END;
  IF ACHSE1_NAH_VZ (ZIEL, SIGMA) THEN
    BEGIN
      CODE := LOESEN_ACHSE1 (G, ZIEL, ALT, PM, SIGMA, TRUE, L);
      GOTO 99;
    END;
  TG := ZIEL_AUS (G, ZIEL);
  CANDS.LEN := 0;
  KARTEN[1] := KARTE_NEU (0.0, 0.5*PI_D, 0);
  KARTEN[2] := KARTE_NEU (PI_D, 0.5*PI_D, 0);
  NKARTE := 2;
  (* GLOBAL STAGE: 13 EQUALLY SPACED VALUES GIVE BOTH LEVEL-0 CHARTS *)
  FOR J := 0 TO BERN_GRAD DO
    H_WERT (G, TG, GLOBAL_HALB_BITS.D[J, 0], GLOBAL_HALB_BITS.D[J, 1], V[J], ERR[J]);
  FOR K := 0 TO 1 DO
    BERN_APPLY (GLOBAL_BITS.D[K], V, ERR, KOEF[K], KOEF_BOUND[K]);
  NEXT := 1;
  CERTIFIED := 0;
  CODE := TE_KEINE_KONV;
  WHILE NEXT <= NKARTE DO
  BEGIN
    CH := KARTEN[NEXT];
    IF NEXT <= 2
    THEN
      BEGIN
        B := KOEF[NEXT - 1];
        BOUND := KOEF_BOUND[NEXT - 1];
      END
    ELSE
      BEGIN
        FOR J := 0 TO BERN_GRAD DO
        BEGIN
          KARTE_BEI (CH, NODES_BITS.D[J], LAM, MU, N);
          H_WERT (G, TG, LAM, MU, V[J], ERR[J]);
          W := POW12 (N);
          V[J] := V[J]*W;
          ERR[J] := ERR[J]*W;
        END;
        BERN_FROM_VALUES (V, ERR, B, BOUND);
      END;
    INC (NEXT);
    BERN_ISOLATE (B, BOUND, ST);
    INC (L.KARTEN);
    L.TEILUNGEN := L.TEILUNGEN + ST.TEILUNGEN;
    IF ST.UEBERLAUF THEN GOTO 99;
    FOR I := 1 TO ST.LEN DO
      WITH ST.LISTE[I] DO
        CASE ART OF
          ART_EINE :
            BEGIN
              INC (CERTIFIED);
              IF NOT ANHAENGEN (CANDS, CH, WURZEL) THEN GOTO 99;
            END;
          ART_HAUFEN :
            IF NOT ANHAENGEN (CANDS, CH, 0.5*(LO + HI)) THEN GOTO 99;
          ART_OFFEN :
            IF CH.LEVEL < LOCAL_LEVELS
            THEN
              BEGIN
                IF NKARTE = MAX_KARTEN THEN GOTO 99;
                A := KARTE_THETA (CH, LO);
                BB := KARTE_THETA (CH, HI);
                HALF := FMIN_R (0.5*(BB - A)*LOCAL_GROW, 0.5*PI_D);
                INC (NKARTE);
                KARTEN[NKARTE] := KARTE_NEU (0.5*(A + BB), HALF, CH.LEVEL + 1);
              END
            ELSE
              BEGIN
                L.UNSICHER := TRUE;
                IF NOT (ANHAENGEN (CANDS, CH, LO) AND ANHAENGEN (CANDS, CH, 0.5*(LO + HI))
                        AND ANHAENGEN (CANDS, CH, HI)) THEN GOTO 99;
              END;
        END;
  END;
  SCHULTER_SINGULAER := FALSE;
  FOR I := 1 TO CANDS.LEN DO
    POLIEREN (G, ZIEL, ALT, TG, CANDS.LISTE[I], L, SCHULTER_SINGULAER);
  (* TWO SOLUTIONS SHARING G5 WHERE THE TOOL AXIS MEETS AXIS 1 (continuum.rs) *)
  GETEILT_STARTS (G, TG.Z6, TG.O5, ST8);
  FOR I := 1 TO ST8.N DO
  BEGIN
    P := IK_PROBLEM (ZIEL, ALT, ST8.MIT_VZ[I], ST8.VZ[I]);
    START_POLIEREN (G, P, ST8.Q[I], 0, L, SCHULTER_SINGULAER);
  END;
  IF SCHULTER_SINGULAER THEN
    BEGIN
      CODE := TE_GELENK_2;
      GOTO 99;
    END;
  IF L.LEN = 0 THEN
    BEGIN
      (* CERTAIN ROOTS THAT NO NEWTON START COULD POLISH ARE A CONVERGENCE *)
      (* FAILURE; NO CERTAIN ROOT MEANS NO SOLUTION                        *)
      IF CERTIFIED > 0 THEN CODE := TE_KEINE_KONV
      ELSE CODE := LEER_KLASSIFIZIEREN (G, TG);
      GOTO 99;
    END;
  BESCHRIFTEN (G, PM, L);
  CODE := TE_OK;
99:
  ALLE_LOESUNGEN := CODE;
END;

INITIALIZATION
  KONSTANTE_PRUEFEN ('MERGE_TOL_RAD', MERGE_TOL_RAD, $3E7AD7F29ABCAF48);
  KONSTANTE_PRUEFEN ('BRANCH_REL_TOL', BRANCH_REL_TOL, $3EB0C6F7A0B5ED8D);
  KONSTANTE_PRUEFEN ('BRANCH_ERR_ULPS', BRANCH_ERR_ULPS, $4030000000000000);
  KONSTANTE_PRUEFEN ('LOCAL_GROW', LOCAL_GROW, $3FF4000000000000);
  KONSTANTE_PRUEFEN ('STEEP_SIN5', STEEP_SIN5, $3FC999999999999A);
  KONSTANTE_PRUEFEN ('REFINE_STEP', REFINE_STEP, $3E80000000000000);
  KONSTANTE_PRUEFEN ('REFINE_HALF_C', REFINE_HALF_C, $3FEFFFFFFFFFFFF0);
  KONSTANTE_PRUEFEN ('REFINE_HALF_S', REFINE_HALF_S, $3E6FFFFFFFFFFFFB);
  KONSTANTE_PRUEFEN ('REFINE_MAX_RAD', REFINE_MAX_RAD, $3F50624DD2F1A9FC);
  KONSTANTE_PRUEFEN ('SET_AXIS1_MM', SET_AXIS1_MM, $3DDB7CDFD9D7BDBB);
  KONSTANTE_PRUEFEN ('SET_AXIS1_TILT', SET_AXIS1_TILT, $3D3C25C268497682);
  KONSTANTE_PRUEFEN ('SHARED_LINE_MM', SHARED_LINE_MM, $3FF0000000000000);
  KONSTANTE_PRUEFEN ('NEAR_AXIS1_MM', NEAR_AXIS1_MM, $3FF0000000000000);
  KONSTANTE_PRUEFEN ('NEAR_AXIS1_TILT', NEAR_AXIS1_TILT, $3D719799812DEA11);
END.
