(*============================================================================*)
(* t35_points: the deterministic generator of the golden point sets.          *)
(*                                                                            *)
(*   t35_points OUTDIR MD1.toml [MD2.toml ...]                                *)
(*                                                                            *)
(* For every machine-data file MD.toml it writes OUTDIR/MD_vtran.csv and      *)
(* OUTDIR/MD_rtran.csv (formats: README.md, "Golden files"). The rows come    *)
(* from a SplitMix64 generator seeded with SEED0 XOR FNV-1a-64(MD), MD being  *)
(* the file name without ".toml", so every file depends only on its own       *)
(* machine data. The ids carry the category (README.md, "Point sets"):        *)
(*                                                                            *)
(*   rnd   random workspace            near  old values near the result       *)
(*   w5z   G5 = 0 exactly              w5n   G5 = +-1E-3, 1E-4 (1E-5 VTRAN)   *)
(*   ax1z  W on axis 1 exactly         ax1n  W 1E-3..1 mm from axis 1         *)
(*   strz  stretched arm exactly       strn  near the stretched arm           *)
(*   fldz  folded arm exactly          fldn  near the folded arm              *)
(*   ax2z  W on axis 2 (L56 = L2)      ax2n  W near axis 2                    *)
(*   a90z  A = +-90 deg exactly        a90n  A = +-90 deg -+ 1E-3, 1E-4 rad   *)
(*   unw   unwrapping across +-180 deg and multi-turn old values              *)
(*   far   beyond reach (quick reject, and just beyond the stretched arm)     *)
(*   inner inside the inner limit (|L2 - L56| > 0 only)                       *)
(*   in3   code 3: every wrist point inside the inner limit, whichever way    *)
(*         axis 1 turns (|L2 - L56| > L3 + L7 + 2*L6 only: piap_short)        *)
(*   nan   NaN, +Inf, -Inf in every input column                             *)
(*   kin   invalid KIN: out of 1..10, out of -128..127, uninitialised slots   *)
(*   ext   external axes (AXANZ > 6)                                          *)
(*   dom   beyond the input domain (code 14)  domin  at its bounds, subnormal *)
(*   o20   RTRAN old MK within +-20 deg      o90   within +-90 deg            *)
(*   ouni  RTRAN old MK of random joints (issue 9: old values far away)       *)
(*   all0, all20, alluni, allsg  the every-solution file MD_all.csv           *)
(*                                                                            *)
(* Poses of RTRAN rows are made by VTRANP35 of unit T35 from generated        *)
(* joints; the old MK are the joints plus a perturbation (mostly up to 0.01  *)
(* rad per axis, some up to 0.03 rad, a few exactly 0).                       *)
(*============================================================================*)
PROGRAM T35_POINTS;

USES SYSUTILS, MATH, T35, T35_MATH, T35_IO, T35_ALL, T35_NEAR;

CONST
  SEED0 :QWORD = QWORD ($7435000000000003);   (* documented in README.md     *)
  NRND_V = 2700;    (* VTRAN random workspace rows                           *)
  NRND_R = 3000;    (* RTRAN random workspace rows                           *)
  (* the stability test of RTRAN rows (FUNCTION STABLE, README.md)           *)
  NUDGE_BIG_DEG = 1.0E-6;
  NUDGE_DEG = 1.0E-11;
  STABLE_DEG = 1.0E-10;
  TOL_FINE_MM = 1.0E-11;
  POSE_STABLE_DEG = 2.5E-10;  (* MK under the one-ulp pose nudge (criterion 4) *)
  TIE_DEG = 1.0E-9;           (* trafo.rs NEAREST_TIE_RAD in degrees        *)
  TIE_GUARD_DEG = 5.0E-10;    (* the margin kept from a tie decision        *)
  NEAREST_CHECK_DEG = 1.0E-7; (* RTRAN against the nearest of RTRANP35_ALL  *)
  NFAR = 1000;      (* RTRAN rows per far old-value set (o20, o90, ouni)     *)
  NALL = 300;       (* poses of the every-solution file                      *)
  SIN5_MIN = 1.0E-2;  (* every solution of the every-solution file this far *)
                      (* from the wrist singularity (ABS(SIN G5))            *)
  TWO_M53 :REAL = 1.1102230246251565E-16;   (* 2^-53                          *)

VAR
  STATE :QWORD;
  OUTDIR, MDPATH, MDNAME :ANSISTRING;
  INFO :TMD_INFO;
  N :INTEGER;                       (* columns per group = AXANZ             *)
  FV, FR :TEXT;
  NV, NR :LONGINT;                  (* rows written                          *)
  SEQ :LONGINT;                     (* running id number                     *)
  BUFV, BUFR :ARRAY [0..65535] OF CHAR;
  LIM0 :TLIMITS35;                  (* the limits of the machine data        *)
  K, I :INTEGER;

(*--------------------------------------------------------------------------*)
(* SplitMix64 (Steele, Lea, Flood 2014), 2^-53 resolution doubles           *)
(*--------------------------------------------------------------------------*)
{$PUSH}{$Q-}{$R-}
FUNCTION NEXT64 :QWORD;
VAR Z :QWORD;
BEGIN
  STATE := STATE + QWORD ($9E3779B97F4A7C15);
  Z := STATE;
  Z := (Z XOR (Z SHR 30)) * QWORD ($BF58476D1CE4E5B9);
  Z := (Z XOR (Z SHR 27)) * QWORD ($94D049BB133111EB);
  NEXT64 := Z XOR (Z SHR 31);
END;

FUNCTION FNV1A (CONST S :ANSISTRING) :QWORD;
VAR H :QWORD;
    I :INTEGER;
BEGIN
  H := QWORD ($CBF29CE484222325);
  FOR I := 1 TO LENGTH (S) DO
    H := (H XOR ORD (S[I])) * QWORD ($100000001B3);
  FNV1A := H;
END;
{$POP}

FUNCTION U01 :REAL;                 (* [0, 1) *)
BEGIN
  U01 := (NEXT64 SHR 11) * TWO_M53;
END;

FUNCTION UNI (A, B :REAL) :REAL;
BEGIN
  UNI := A + (B - A) * U01;
END;

FUNCTION IRAND (N :INTEGER) :INTEGER;  (* 0..N-1 *)
BEGIN
  IRAND := NEXT64 MOD QWORD (N);
END;

FUNCTION SIGNR :REAL;
BEGIN
  IF NEXT64 AND 1 = 0 THEN SIGNR := 1.0 ELSE SIGNR := -1.0;
END;

FUNCTION LOGUNI (A, B :REAL) :REAL;     (* log-uniform in [A, B], A, B > 0 *)
BEGIN
  LOGUNI := LM_EXP (UNI (LM_LOG (A), LM_LOG (B)));
END;

(*--------------------------------------------------------------------------*)
(* Rows                                                                     *)
(*--------------------------------------------------------------------------*)

FUNCTION NEXT_ID (CONST CAT :ANSISTRING) :ANSISTRING;
BEGIN
  INC (SEQ);
  NEXT_ID := CAT + '-' + INTTOSTR (SEQ);
END;

(* A field: FMT_R, or the spelling S when S <> ''                           *)
FUNCTION FLD (X :REAL) :ANSISTRING;
BEGIN
  FLD := FMT_R (X);
END;

VAR SPELL :ARRAY [1..2, 1..MAX_ACHS] OF ANSISTRING;  (* raw spellings        *)

PROCEDURE CLEAR_SPELL;
VAR I, J :INTEGER;
BEGIN
  FOR I := 1 TO 2 DO FOR J := 1 TO MAX_ACHS DO SPELL[I, J] := '';
END;

FUNCTION ROW_TEXT (CONST ID :ANSISTRING; KIN :INT64; CONST A, B :REALFELD) :ANSISTRING;
VAR S :ANSISTRING;
    I :INTEGER;
BEGIN
  S := ID + ',' + INTTOSTR (KIN);
  FOR I := 1 TO N DO
    IF SPELL[1, I] <> '' THEN S := S + ',' + SPELL[1, I] ELSE S := S + ',' + FLD (A[I]);
  FOR I := 1 TO N DO
    IF SPELL[2, I] <> '' THEN S := S + ',' + SPELL[2, I] ELSE S := S + ',' + FLD (B[I]);
  ROW_TEXT := S;
END;

PROCEDURE WRITE_V (CONST CAT :ANSISTRING; KIN :INT64; CONST MK, RK_ALT :REALFELD);
BEGIN
  WRITELN (FV, ROW_TEXT (NEXT_ID (CAT), KIN, MK, RK_ALT));
  INC (NV);
  CLEAR_SPELL;
END;

(* Dropped RTRAN rows per category                                          *)
VAR DROP_CAT :ARRAY [1..32] OF ANSISTRING;
    DROP_N :ARRAY [1..32] OF LONGINT;
    NDROP :INTEGER;

PROCEDURE COUNT_DROP (CONST CAT :ANSISTRING);
VAR I :INTEGER;
BEGIN
  FOR I := 1 TO NDROP DO
    IF DROP_CAT[I] = CAT THEN
      BEGIN
        INC (DROP_N[I]);
        EXIT;
      END;
  INC (NDROP);
  DROP_CAT[NDROP] := CAT;
  DROP_N[NDROP] := 1;
END;

(* An RTRAN case is kept only if its answer is defined to well below the     *)
(* golden tolerance (README.md, "Point sets"). Near a singularity the IK's  *)
(* answer can hang on the last bits of the arithmetic, and then two         *)
(* implementations that round differently pick different answers (the     *)
(* Rust core rounds as this reference since issue 14; the filter keeps the *)
(* files fair for any that does not):                                      *)
(*  1. nudging every old MK by +-NUDGE_BIG_DEG must give the same TRANS_ERR  *)
(*     (a failing Newton must not be chaotic);                              *)
(*  2. nudging them by +-NUDGE_DEG must give the same TRANS_ERR, iteration   *)
(*     count and MK within STABLE_DEG;                                      *)
(*  3. a successful case solved again to TOL_FINE_MM must give MK within    *)
(*     STABLE_DEG (the answer must not depend on where in the TOL_POS ball  *)
(*     Newton stopped: near G5 = 0 that moves G4 by |dq|/|sin G5|);         *)
(*  4. nudging every coordinate of the pose by one ulp, either way (another *)
(*     rounding of the trigonometry moves an implementation's flange frame  *)
(*     by about that), must give the same TRANS_ERR. Neither the MK (near a *)
(*     singularity they legitimately move under a nudge of the pose) nor    *)
(*     the iteration count are compared: after a fallback the count adds    *)
(*     the Newton evaluations of every polished root, whose closed-form     *)
(*     starts have residuals near TOL_POS, so it moves by 1 under such a    *)
(*     nudge in 15 % of the far cases (measured); it is informational.     *)
(*  5. the two nearest solutions (RTRANP35_ALL) must not be tied within     *)
(*     TIE_GUARD_DEG of the tie rule: their L-infinity distances from the   *)
(*     old MK differ by more than TIE_DEG + TIE_GUARD_DEG, or by less than  *)
(*     TIE_DEG - TIE_GUARD_DEG with Euclidean norms more than TIE_GUARD_DEG *)
(*     apart (else either could be returned).                               *)
(* Also counted, never dropped: a result farther than NEAREST_CHECK_DEG     *)
(* from the nearest member of RTRANP35_ALL (a bug: there are none).         *)
FUNCTION SOLVE_ONCE (CONST RK, ALT :REALFELD; VAR M :REALFELD; VAR ITER :INTEGER) :INTEGER;
VAR R :REALFELD;
BEGIN
  R := RK;
  M := ALT;
  RTRANP35 (R, M, 1);
  SOLVE_ONCE := TRANS_ERR;
  ITER := TRAFO_GLOBAL[1].IK_ITER;
END;

VAR WHY :ARRAY [1..6] OF LONGINT;  (* drops by reason: code under the big  *)
                                   (* nudge, code/iterations under the     *)
                                   (* small one, MK under it, fine solve,  *)
                                   (* pose nudge, tie                      *)
    NOT_NEAREST :LONGINT;          (* results not the nearest (diagnostic) *)

(* L-infinity and Euclidean distance of MK[1..6] from ALT[1..6] (degrees)    *)
PROCEDURE ABSTAND_DEG (CONST MK, ALT :REALFELD; VAR LINF, L2 :REAL);
VAR I :INTEGER;
    D :REAL;
BEGIN
  LINF := 0.0;
  L2 := 0.0;
  FOR I := 1 TO 6 DO
  BEGIN
    D := ABS (MK[I] - ALT[I]);
    IF D > LINF THEN LINF := D;
    L2 := L2 + D*D;
  END;
  L2 := SQRT (L2);
END;

(* Criterion 5 for solutions A and B of the old MK ALT: FALSE when tied      *)
FUNCTION UNTIED (CONST A, B, ALT :REALFELD) :BOOLEAN;
VAR AI, A2, BI, B2, DI, D2 :REAL;
BEGIN
  ABSTAND_DEG (A, ALT, AI, A2);
  ABSTAND_DEG (B, ALT, BI, B2);
  DI := ABS (AI - BI);
  D2 := ABS (A2 - B2);
  UNTIED := (DI > TIE_DEG + TIE_GUARD_DEG)
            OR ((DI < TIE_DEG - TIE_GUARD_DEG) AND (D2 > TIE_GUARD_DEG));
END;

(* The pose RK with every nonzero coordinate moved to its neighbouring      *)
(* double, away from zero (S = 1) or towards it (S = -1). A variant record, *)
(* not ABSOLUTE (README.md, "Floating point").                              *)
TYPE TBITS = RECORD CASE BOOLEAN OF
  FALSE : (D :REAL);
  TRUE  : (B :INT64);
END;

PROCEDURE POSE_NUDGE (CONST RK :REALFELD; S :INTEGER; VAR R :REALFELD);
VAR I :INTEGER;
    U :TBITS;
BEGIN
  R := RK;
  FOR I := 1 TO 6 DO
    IF RK[I] <> 0.0 THEN
      BEGIN
        U.D := RK[I];
        U.B := U.B + S;
        R[I] := U.D;
      END;
END;

FUNCTION STABLE (CONST RK, ALT :REALFELD) :BOOLEAN;
VAR M0, M1, A1, R1 :REALFELD;
    C0, I0, I1, K, I, NS :INTEGER;
    L :TLIMITS35;
    ALLE :TALLE_MK;
    KFG :TALLE_KFG;
    GAP :REAL;
BEGIN
  STABLE := FALSE;
  C0 := SOLVE_ONCE (RK, ALT, M0, I0);
  FOR K := 0 TO 3 DO
  BEGIN
    A1 := ALT;
    FOR I := 1 TO 6 DO
      IF K < 2 THEN A1[I] := ALT[I] + (2*K - 1) * NUDGE_BIG_DEG
      ELSE A1[I] := ALT[I] + (2*K - 5) * NUDGE_DEG;
    IF SOLVE_ONCE (RK, A1, M1, I1) <> C0 THEN
      BEGIN
        IF K < 2 THEN INC (WHY[1]) ELSE INC (WHY[2]);
        EXIT;
      END;
    IF (K >= 2) AND (C0 = 0) THEN
      BEGIN
        IF I1 <> I0 THEN BEGIN INC (WHY[2]); EXIT; END;
        FOR I := 1 TO 6 DO
          IF NOT (ABS (M1[I] - M0[I]) <= STABLE_DEG) THEN BEGIN INC (WHY[3]); EXIT; END;
      END;
  END;
  IF C0 = 0 THEN
    BEGIN
      L := LIM0;
      L.TOL_POS := TOL_FINE_MM;
      L.MAX_ITER := MAX_ITER_LIMIT;
      IF SET_LIMITS35 (L, 1) <> 0 THEN FAIL ('t35_points: SET_LIMITS35 failed');
      K := SOLVE_ONCE (RK, ALT, M1, I1);
      IF SET_LIMITS35 (LIM0, 1) <> 0 THEN FAIL ('t35_points: SET_LIMITS35 failed');
      IF K <> 0 THEN BEGIN INC (WHY[4]); EXIT; END;
      FOR I := 1 TO 6 DO
        IF NOT (ABS (M1[I] - M0[I]) <= STABLE_DEG) THEN BEGIN INC (WHY[4]); EXIT; END;
    END;
  FOR K := 0 TO 1 DO
  BEGIN
    POSE_NUDGE (RK, 2*K - 1, R1);
    IF SOLVE_ONCE (R1, ALT, M1, I1) <> C0 THEN BEGIN INC (WHY[5]); EXIT; END;
    IF C0 = 0 THEN
      FOR I := 1 TO 6 DO
        IF NOT (ABS (M1[I] - M0[I]) <= POSE_STABLE_DEG) THEN BEGIN INC (WHY[5]); EXIT; END;
  END;
  IF C0 = 0 THEN
    BEGIN
      NS := RTRANP35_ALL (RK, ALT, ALLE, KFG, 1);
      IF NS < 1 THEN FAIL ('t35_points: RTRANP35 solved a pose that RTRANP35_ALL did not');
      IF (NS >= 2) AND NOT UNTIED (ALLE[1], ALLE[2], ALT) THEN BEGIN INC (WHY[6]); EXIT; END;
      (* as crates/rho3-t35/tests/nearest.rs: within NEAREST_CHECK_DEG, or   *)
      (* 1E-3 of the L-infinity gap to the next solution near a singularity  *)
      GAP := 0.0;
      IF NS >= 2 THEN
        FOR I := 1 TO 6 DO
          IF ABS (ALLE[1][I] - ALLE[2][I]) > GAP THEN GAP := ABS (ALLE[1][I] - ALLE[2][I]);
      GAP := 1.0E-3 * GAP;
      IF GAP < NEAREST_CHECK_DEG THEN GAP := NEAREST_CHECK_DEG;
      FOR I := 1 TO 6 DO
        IF NOT (ABS (M0[I] - ALLE[1][I]) <= GAP) THEN
          BEGIN
            INC (NOT_NEAREST);
            IF NOT_NEAREST <= 5 THEN
              WRITELN ('  not the nearest: RTRAN axis ', I, ' ', FMT_R (M0[I]), ', nearest ',
                       FMT_R (ALLE[1][I]), ' of ', NS, ' solutions');
            BREAK;
          END;
    END;
  STABLE := TRUE;
END;

PROCEDURE WRITE_R (CONST CAT :ANSISTRING; KIN :INT64; CONST RK, MK_ALT :REALFELD);
VAR I :INTEGER;
    PLAIN :BOOLEAN;
BEGIN
  PLAIN := KIN = 1;
  FOR I := 1 TO MAX_ACHS DO
    IF (SPELL[1, I] <> '') OR (SPELL[2, I] <> '') THEN PLAIN := FALSE;
  IF PLAIN AND NOT STABLE (RK, MK_ALT) THEN
    BEGIN
      COUNT_DROP (CAT);
      CLEAR_SPELL;
      EXIT;
    END;
  WRITELN (FR, ROW_TEXT (NEXT_ID (CAT), KIN, RK, MK_ALT));
  INC (NR);
  CLEAR_SPELL;
END;

(*--------------------------------------------------------------------------*)
(* Joints                                                                   *)
(*--------------------------------------------------------------------------*)

PROCEDURE ZERO (VAR A :REALFELD);
VAR I :INTEGER;
BEGIN
  FOR I := 1 TO MAX_ACHS DO A[I] := 0.0;
END;

PROCEDURE RAND_EXT (VAR A :REALFELD);   (* external axes 7..N *)
VAR I :INTEGER;
BEGIN
  FOR I := 7 TO N DO A[I] := UNI (-2000.0, 2000.0);
END;

(* MK (degrees) of the DH joint variables G (rad): the decoupling, then the *)
(* zero offsets removed (trafo.rs decouple)                                 *)
PROCEDURE MK_OF_G (CONST G :ARRAY OF REAL; VAR MK :REALFELD);
VAR PM, M2, M4, M5 :REAL;
BEGIN
  WITH TRAFO_GLOBAL[1] DO
  BEGIN
    PM := PM_1;
    M2 := PM*G[1];
    M4 := PM*G[3];
    M5 := PM*G[4] - KOPPL.F1*M4;
    MK[1] := (PM*G[0] - ZERO_OFS[1]) * RAD_TO_DEG;
    MK[2] := (M2 - ZERO_OFS[2]) * RAD_TO_DEG;
    MK[3] := (PM*G[2] - KOPPL.F4*M2 - ZERO_OFS[3]) * RAD_TO_DEG;
    MK[4] := (M4 - ZERO_OFS[4]) * RAD_TO_DEG;
    MK[5] := (M5 - ZERO_OFS[5]) * RAD_TO_DEG;
    MK[6] := (PM*G[5] - KOPPL.F2*M4 - KOPPL.F3*M5 - ZERO_OFS[6]) * RAD_TO_DEG;
  END;
END;

(* Random DH joints: G5 kept away from 0 (|G5| >= G5MIN rad)                 *)
PROCEDURE RAND_G (VAR G :ARRAY OF REAL; G5MIN :REAL);
BEGIN
  G[0] := UNI (-PI_D, PI_D);
  G[1] := UNI (-1.4, 1.4);
  G[2] := UNI (-2.4, 2.4);
  G[3] := UNI (-PI_D, PI_D);
  REPEAT G[4] := UNI (-2.6, 2.6) UNTIL ABS (G[4]) >= G5MIN;
  G[5] := UNI (-PI_D, PI_D);
END;

(* Random MK in the machine's ranges (degrees), G5 at least 0.05 rad from 0 *)
PROCEDURE RAND_MK (VAR MK :REALFELD);
VAR G :ARRAY [0..5] OF REAL;
BEGIN
  ZERO (MK);
  RAND_G (G, 0.05);
  MK_OF_G (G, MK);
  RAND_EXT (MK);
END;

(* The pose of MK with old O, A, T = 0; FALSE if VTRANP35 fails             *)
FUNCTION POSE (CONST MK :REALFELD; VAR RK :REALFELD) :BOOLEAN;
VAR M :REALFELD;
BEGIN
  M := MK;
  ZERO (RK);
  VTRANP35 (M, RK, 1);
  POSE := TRANS_ERR = 0;
END;

(* Old MK for RTRAN: MK plus up to AMP rad per axis 1..6; external axes      *)
(* random (they are overwritten)                                            *)
PROCEDURE PERTURB (CONST MK :REALFELD; AMP :REAL; VAR ALT :REALFELD);
VAR I :INTEGER;
BEGIN
  ZERO (ALT);
  FOR I := 1 TO 6 DO ALT[I] := MK[I] + UNI (-AMP, AMP) * RAD_TO_DEG;
  RAND_EXT (ALT);
END;

FUNCTION RAND_AMP :REAL;          (* mostly 0.01 rad, some 0.03 rad *)
BEGIN
  IF IRAND (4) = 0 THEN RAND_AMP := 0.03 ELSE RAND_AMP := 0.01;
END;

(* Old O, A, T for VTRAN: the result plus up to 3 degrees, whole turns      *)
(* added with TURNS                                                          *)
PROCEDURE OLD_OAT_NEAR (CONST RES :REALFELD; TURNS :BOOLEAN; VAR ALT :REALFELD);
VAR I :INTEGER;
BEGIN
  ZERO (ALT);
  FOR I := 4 TO 6 DO
  BEGIN
    ALT[I] := RES[I] + UNI (-3.0, 3.0);
    IF TURNS THEN ALT[I] := ALT[I] + 360.0 * (IRAND (7) - 3);
  END;
  FOR I := 1 TO 3 DO ALT[I] := UNI (-100.0, 100.0);   (* ignored by VTRAN *)
  RAND_EXT (ALT);
END;

PROCEDURE OLD_OAT_RAND (VAR ALT :REALFELD);
VAR I :INTEGER;
BEGIN
  ZERO (ALT);
  FOR I := 4 TO 6 DO ALT[I] := UNI (-200.0, 200.0);
  RAND_EXT (ALT);
END;

(* Both rows for the joints MK of category CAT: the VTRAN row (old O, A, T  *)
(* near the result) and the RTRAN row of its pose (old MK perturbed by AMP) *)
PROCEDURE BOTH_OR_V (CONST CAT :ANSISTRING; CONST MK :REALFELD; AMP :REAL;
                     WITH_R :BOOLEAN);
VAR RK, ALT :REALFELD;
BEGIN
  IF NOT POSE (MK, RK) THEN EXIT;
  OLD_OAT_NEAR (RK, IRAND (3) = 0, ALT);
  WRITE_V (CAT, 1, MK, ALT);
  IF NOT WITH_R THEN EXIT;
  RAND_EXT (RK);
  PERTURB (MK, AMP, ALT);
  WRITE_R (CAT, 1, RK, ALT);
END;

PROCEDURE BOTH (CONST CAT :ANSISTRING; CONST MK :REALFELD; AMP :REAL);
BEGIN
  BOTH_OR_V (CAT, MK, AMP, TRUE);
END;

(*--------------------------------------------------------------------------*)
(* Geometry of the arm (dk.rs), in the DH joint variables                   *)
(*--------------------------------------------------------------------------*)

(* G3 for the wrist point at RHO (MM) from axis 1, given G2; FALSE if none  *)
FUNCTION G3_FOR_RHO (G2, RHO :REAL; VAR G3 :REAL) :BOOLEAN;
VAR C :REAL;
BEGIN
  WITH TRAFO_GLOBAL[1], ARM DO
  BEGIN
    (* RHO = L3 - L2*S2 + L56*COS_R (G2+G3+GAMMA) *)
    C := (RHO - L3 + L2*SIN_R (G2)) / L56;
    IF ABS (C) > 0.999 THEN
      BEGIN
        G3_FOR_RHO := FALSE;
        EXIT;
      END;
    G3 := SIGNR * LM_ACOS (C) - GAMMA - G2;
    G3 := UNWRAP_NEAR (G3, 0.0);
    G3_FOR_RHO := TRUE;
  END;
END;

(* The shoulder point O1 and the wrist point W of G (robot-foot frame)      *)
PROCEDURE O1_W (CONST G :ARRAY OF REAL; VAR O1, W :TPOS_VEKTOR);
VAR S1, C1, S2, C2, S23, C23, RHO :REAL;
BEGIN
  WITH TRAFO_GLOBAL[1], ARM DO
  BEGIN
    S1 := SIN_R (G[0]); C1 := COS_R (G[0]);
    S2 := SIN_R (G[1]); C2 := COS_R (G[1]);
    S23 := SIN_R (G[1] + G[2]); C23 := COS_R (G[1] + G[2]);
    RHO := L3 - L2*S2 - L4*S23 + L5*C23;
    W.VEC[1] := -S1*RHO; W.VEC[2] := C1*RHO;
    W.VEC[3] := L1 + L2*C2 + L4*C23 + L5*S23;
    O1.VEC[1] := -L3*S1; O1.VEC[2] := L3*C1; O1.VEC[3] := L1;
  END;
END;

(* The signed distance of W from axis 1 along x1 = (-S1, C1, 0)           *)
FUNCTION RHO_W (CONST G :ARRAY OF REAL) :REAL;
VAR O1, W :TPOS_VEKTOR;
BEGIN
  O1_W (G, O1, W);
  RHO_W := -SIN_R (G[0]) * W.VEC[1] + COS_R (G[0]) * W.VEC[2];
END;

(* RK with the position moved by X mm along the direction O1 -> W of G      *)
(* (turned into the RKS by the base frame)                                  *)
PROCEDURE PUSH_RADIAL (CONST G :ARRAY OF REAL; X :REAL; VAR RK :REALFELD);
VAR O1, W :TPOS_VEKTOR;
    U :ARRAY [1..3] OF REAL;
    D :REAL;
    I, J :INTEGER;
BEGIN
  O1_W (G, O1, W);
  D := 0.0;
  FOR I := 1 TO 3 DO D := D + SQR (W.VEC[I] - O1.VEC[I]);
  D := SQRT (D);
  FOR I := 1 TO 3 DO U[I] := (W.VEC[I] - O1.VEC[I]) / D;
  WITH TRAFO_GLOBAL[1] DO
    FOR I := 1 TO 3 DO
      FOR J := 1 TO 3 DO
        RK[I] := RK[I] + X * RKSYS.ORI.MAT[I, J] * U[J];
END;

PROCEDURE SET_EPS_CA (EPS :REAL);
VAR L :TLIMITS35;
BEGIN
  L := LIM0;
  L.EPS_CA := EPS;
  IF SET_LIMITS35 (L, 1) <> 0 THEN FAIL ('t35_points: SET_LIMITS35 failed');
END;

(*--------------------------------------------------------------------------*)
(* The categories                                                           *)
(*--------------------------------------------------------------------------*)

PROCEDURE GEN_RANDOM;
VAR I :INTEGER;
    MK, RK, ALT :REALFELD;
BEGIN
  (* VTRAN: random joints, old O, A, T random or near the result *)
  FOR I := 1 TO NRND_V DO
  BEGIN
    RAND_MK (MK);
    IF IRAND (2) = 0 THEN
      BEGIN
        OLD_OAT_RAND (ALT);
        WRITE_V ('rnd', 1, MK, ALT);
      END
    ELSE IF POSE (MK, RK) THEN
      BEGIN
        OLD_OAT_NEAR (RK, IRAND (4) = 0, ALT);
        WRITE_V ('near', 1, MK, ALT);
      END;
  END;
  (* RTRAN: poses of random joints; old = joints + 0.01 / 0.03 rad, or exact *)
  FOR I := 1 TO NRND_R DO
  BEGIN
    RAND_MK (MK);
    IF NOT POSE (MK, RK) THEN CONTINUE;
    RAND_EXT (RK);
    IF IRAND (20) = 0
    THEN
      BEGIN
        ALT := MK;
        RAND_EXT (ALT);
      END
    ELSE PERTURB (MK, RAND_AMP, ALT);
    WRITE_R ('rnd', 1, RK, ALT);
  END;
END;

PROCEDURE GEN_WRIST;
VAR I :INTEGER;
    G :ARRAY [0..5] OF REAL;
    MK :REALFELD;
    D :REAL;
BEGIN
  FOR I := 1 TO 250 DO
  BEGIN
    RAND_G (G, 0.0);
    G[4] := 0.0;
    ZERO (MK);
    MK_OF_G (G, MK);
    IF I MOD 3 = 0 THEN
      BEGIN                     (* MK4 = MK5 = 0: G5 = 0 exactly with coupling *)
        (* (with zero offsets MK = -Z: G5 = 0 up to rounding)                *)
        MK[4] := 0.0 - TRAFO_GLOBAL[1].ZERO_OFS[4] * RAD_TO_DEG;
        MK[5] := 0.0 - TRAFO_GLOBAL[1].ZERO_OFS[5] * RAD_TO_DEG;
      END;
    RAND_EXT (MK);
    BOTH ('w5z', MK, RAND_AMP);
  END;
  (* G5 = +-1E-3, +-1E-4 rad: VTRAN and RTRAN; +-1E-5 rad: VTRAN only. In  *)
  (* RTRAN, G4 and G6 there hang on the rounding of R3_6 amplified by       *)
  (* 1/|SIN G5| = 1E5: before issue 14, x87 against libm gave up to 3E-9 deg *)
(* (README.md).                                                             *)
  FOR I := 1 TO 375 DO
  BEGIN
    RAND_G (G, 0.0);
    CASE I MOD 3 OF
      0 : D := 1.0E-3;
      1 : D := 1.0E-4;
      ELSE D := 1.0E-5;
    END;
    G[4] := SIGNR * D;
    ZERO (MK);
    MK_OF_G (G, MK);
    RAND_EXT (MK);
    BOTH_OR_V ('w5n', MK, RAND_AMP, D > 2.0E-5);
  END;
END;

PROCEDURE GEN_AXIS1;
VAR I :INTEGER;
    G :ARRAY [0..5] OF REAL;
    MK :REALFELD;
    RHO :REAL;
BEGIN
  I := 0;
  WHILE I < 400 DO
  BEGIN
    RAND_G (G, 0.2);
    IF I < 200 THEN RHO := 0.0 ELSE RHO := SIGNR * LOGUNI (1.0E-3, 1.0);
    IF NOT G3_FOR_RHO (G[1], RHO, G[2]) THEN CONTINUE;
    INC (I);
    ZERO (MK);
    MK_OF_G (G, MK);
    RAND_EXT (MK);
    IF RHO = 0.0 THEN BOTH ('ax1z', MK, RAND_AMP) ELSE BOTH ('ax1n', MK, RAND_AMP);
  END;
END;

(* Stretched (S = +1) or folded (S = -1) arm: G3 + GAMMA = S*PI/2 + D       *)
PROCEDURE GEN_ARM (S :REAL; CONST CZ, CN :ANSISTRING; NZ, NN :INTEGER; DMIN, DMAX :REAL);
VAR I :INTEGER;
    G :ARRAY [0..5] OF REAL;
    MK :REALFELD;
    D :REAL;
BEGIN
  FOR I := 1 TO NZ + NN DO
  BEGIN
    RAND_G (G, 0.2);
    IF I <= NZ THEN D := 0.0 ELSE D := SIGNR * LOGUNI (DMIN, DMAX);
    G[2] := S * PI_HALBE_D - TRAFO_GLOBAL[1].GAMMA + D;
    ZERO (MK);
    MK_OF_G (G, MK);
    RAND_EXT (MK);
    IF I <= NZ THEN BOTH (CZ, MK, RAND_AMP) ELSE BOTH (CN, MK, RAND_AMP);
  END;
END;

(* A = +-90 degrees: the IK solves a pose whose A is set to +-90 (exactly)   *)
(* or to +-90 -+ 1E-3 / 1E-4 rad; the VTRAN row takes the joints found, the  *)
(* RTRAN row the pose                                                       *)
PROCEDURE GEN_A90;
VAR I, TRIES :INTEGER;
    MK, RK, SOL, ALT, RES, RES2 :REALFELD;
    EXACT :BOOLEAN;
    D, A :REAL;
    CAT :ANSISTRING;
BEGIN
  I := 0;
  TRIES := 0;
  WHILE (I < 400) AND (TRIES < 20000) DO
  BEGIN
    INC (TRIES);
    RAND_MK (MK);
    IF NOT POSE (MK, RK) THEN CONTINUE;
    IF ABS (ABS (RK[5]) - 90.0) > 25.0 THEN CONTINUE;
    EXACT := I < 200;
    IF EXACT THEN D := 0.0
    ELSE IF IRAND (2) = 0 THEN D := 1.0E-3 ELSE D := 1.0E-4;
    IF RK[5] > 0.0 THEN A := 90.0 - D * RAD_TO_DEG ELSE A := -90.0 + D * RAD_TO_DEG;
    RK[5] := A;
    SOL := MK;
    RTRANP35 (RK, SOL, 1);
    IF TRANS_ERR <> 0 THEN CONTINUE;
    RAND_EXT (SOL);
    (* the VTRAN row: old O, A, T near the pose *)
    OLD_OAT_NEAR (RK, IRAND (3) = 0, ALT);
    IF EXACT THEN
      BEGIN
        (* keep only joints whose |cos A| is below EPS_CA/10: the branch    *)
        (* decision must not hang on the last ulp                           *)
        (* (singular: O follows the old O, so moving the old O by 10 deg    *)
        (* moves the result)                                                *)
        SET_EPS_CA (LIM0.EPS_CA * 0.1);
        RES := ALT;
        VTRANP35 (SOL, RES, 1);
        RES2 := ALT;
        RES2[4] := ALT[4] + 10.0;
        VTRANP35 (SOL, RES2, 1);
        SET_EPS_CA (LIM0.EPS_CA);
        IF (TRANS_ERR <> 0) OR (ABS (RES2[4] - RES[4] - 10.0) > 1.0E-6) THEN CONTINUE;
        CAT := 'a90z';
      END
    ELSE CAT := 'a90n';
    INC (I);
    WRITE_V (CAT, 1, SOL, ALT);
    RAND_EXT (RK);
    PERTURB (SOL, RAND_AMP, ALT);
    WRITE_R (CAT, 1, RK, ALT);
  END;
END;

(* Unwrapping: joints and old values across +-180 degrees and multi-turn    *)
PROCEDURE GEN_UNWRAP;
VAR I, J :INTEGER;
    MK, RK, ALT :REALFELD;
    T :REAL;
BEGIN
  FOR I := 1 TO 450 DO
  BEGIN
    RAND_MK (MK);
    CASE I MOD 3 OF
      0 : BEGIN                 (* axes 1, 4, 6 near +-180 *)
            FOR J := 1 TO 6 DO
              IF J IN [1, 4, 6] THEN MK[J] := SIGNR * (180.0 + UNI (-0.4, 0.4));
          END;
      1 : BEGIN                 (* multi-turn: axis 6 ~ 700, axis 1 ~ -530, 4 ~ 400 *)
            MK[6] := 700.0 + UNI (-20.0, 20.0);
            MK[1] := -530.0 + UNI (-20.0, 20.0);
            MK[4] := SIGNR * (400.0 + UNI (-20.0, 20.0));
          END;
      2 : BEGIN                 (* several turns on every rotary axis but 2, 3, 5 *)
            MK[1] := MK[1] + 360.0 * (IRAND (5) - 2);
            MK[4] := MK[4] + 360.0 * (IRAND (5) - 2);
            MK[6] := MK[6] + 360.0 * (IRAND (7) - 3);
          END;
    END;
    IF NOT POSE (MK, RK) THEN CONTINUE;
    (* VTRAN: old O, A, T across +-180 from the result, or whole turns away *)
    OLD_OAT_NEAR (RK, TRUE, ALT);
    IF I MOD 2 = 0 THEN
      FOR J := 4 TO 6 DO
        IF RK[J] > 0.0 THEN ALT[J] := RK[J] - 360.0 + UNI (-2.0, 2.0)
        ELSE ALT[J] := RK[J] + 360.0 + UNI (-2.0, 2.0);
    WRITE_V ('unw', 1, MK, ALT);
    (* RTRAN: old = joints + perturbation, and for axes near +-180 the old   *)
    (* value on the other side: the result follows the old value            *)
    RAND_EXT (RK);
    PERTURB (MK, RAND_AMP, ALT);
    IF I MOD 3 = 0 THEN
      FOR J := 1 TO 6 DO
        IF (J IN [1, 4, 6]) AND (IRAND (2) = 0) THEN
          BEGIN
            T := ALT[J];
            IF T > 0.0 THEN ALT[J] := T - 360.0 ELSE ALT[J] := T + 360.0;
          END;
    WRITE_R ('unw', 1, RK, ALT);
  END;
END;

(* Beyond reach and inside the inner limit                                  *)
PROCEDURE GEN_REACH;
VAR I, J, K :INTEGER;
    G :ARRAY [0..5] OF REAL;
    MK, RK, ALT :REALFELD;
    R, INNER, ROOM, DN, DL, C23 :REAL;
    O1, W, P, D :TPOS_VEKTOR;
BEGIN
  WITH TRAFO_GLOBAL[1], ARM DO
    R := L2 + L56 + L3 + R_WRIST + 500.0;
  (* far beyond the quick-reject bound *)
  FOR I := 1 TO 80 DO
  BEGIN
    RAND_MK (MK);
    IF NOT POSE (MK, RK) THEN CONTINUE;
    RK[1] := SIGNR * UNI (1.5, 8.0) * R;
    RK[2] := UNI (-2.0, 2.0) * R;
    RK[3] := UNI (-2.0, 2.0) * R;
    RAND_EXT (RK);
    PERTURB (MK, 0.01, ALT);
    WRITE_R ('far', 1, RK, ALT);
  END;
  (* just beyond the stretched arm: W 10..100 mm beyond reach, on the outer *)
  (* side of axis 1 (else the shoulder turned by 180 deg may still reach    *)
  (* it). Closer, the code (2 or 6) of a failing Newton hangs on where its  *)
  (* last iterate lies, which rounding decides (README.md).                 *)
  I := 0;
  WHILE I < 150 DO
  BEGIN
    RAND_G (G, 0.2);
    G[2] := PI_HALBE_D - TRAFO_GLOBAL[1].GAMMA;
    IF RHO_W (G) <= 0.0 THEN CONTINUE;
    INC (I);
    ZERO (MK);
    MK_OF_G (G, MK);
    IF NOT POSE (MK, RK) THEN CONTINUE;
    PUSH_RADIAL (G, LOGUNI (10.0, 100.0), RK);
    RAND_EXT (RK);
    PERTURB (MK, RAND_AMP, ALT);
    WRITE_R ('far', 1, RK, ALT);
  END;
  (* inside the inner limit: the folded arm pushed towards axis 2 *)
  WITH TRAFO_GLOBAL[1], ARM DO
    INNER := ABS (L2 - L56);
  IF INNER > 2.0 THEN
    FOR I := 1 TO 200 DO
    BEGIN
      RAND_G (G, 0.2);
      G[2] := -PI_HALBE_D - TRAFO_GLOBAL[1].GAMMA;
      ZERO (MK);
      MK_OF_G (G, MK);
      IF NOT POSE (MK, RK) THEN CONTINUE;
      PUSH_RADIAL (G, -UNI (0.02, 0.9) * INNER, RK);
      RAND_EXT (RK);
      PERTURB (MK, RAND_AMP, ALT);
      WRITE_R ('inner', 1, RK, ALT);
    END;
  (* code 3: the flange within ROOM of axis 1 at the shoulder height, so     *)
  (* every wrist point (within R_WRIST of the flange) lies nearer axis 2     *)
  (* than INNER, however axis 1 turns (axis 2 is L3 from that point). The    *)
  (* orientation is that of random joints with G5 = 0, where the flange is   *)
  (* W + L7*Z3.                                                              *)
  WITH TRAFO_GLOBAL[1], ARM DO
    ROOM := INNER - L3 - R_WRIST;
  IF ROOM > 10.0 THEN
    FOR I := 1 TO 120 DO
    BEGIN
      RAND_G (G, 0.0);
      G[4] := 0.0;
      ZERO (MK);
      MK_OF_G (G, MK);
      IF NOT POSE (MK, RK) THEN CONTINUE;
      O1_W (G, O1, W);
      C23 := COS_R (G[1] + G[2]);
      WITH TRAFO_GLOBAL[1], ARM DO
      BEGIN
        P.VEC[1] := W.VEC[1] - L7*SIN_R (G[0])*C23;
        P.VEC[2] := W.VEC[2] + L7*COS_R (G[0])*C23;
        P.VEC[3] := W.VEC[3] + L7*SIN_R (G[1] + G[2]);
      END;
      (* A RANDOM DIRECTION, 0..0.9*ROOM FROM (0, 0, L1) *)
      REPEAT
        DN := 0.0;
        FOR J := 1 TO 3 DO
        BEGIN
          D.VEC[J] := UNI (-1.0, 1.0);
          DN := DN + SQR (D.VEC[J]);
        END;
      UNTIL (DN > 1.0E-4) AND (DN <= 1.0);
      DL := UNI (0.0, 0.9) * ROOM / SQRT (DN);
      D.VEC[1] := D.VEC[1]*DL - P.VEC[1];
      D.VEC[2] := D.VEC[2]*DL - P.VEC[2];
      D.VEC[3] := D.VEC[3]*DL + TRAFO_GLOBAL[1].ARM.L1 - P.VEC[3];
      WITH TRAFO_GLOBAL[1] DO
        FOR J := 1 TO 3 DO
          FOR K := 1 TO 3 DO
            RK[J] := RK[J] + RKSYS.ORI.MAT[J, K] * D.VEC[K];
      RAND_EXT (RK);
      PERTURB (MK, RAND_AMP, ALT);
      WRITE_R ('in3', 1, RK, ALT);
    END;
END;

(* NaN, +Inf, -Inf in every input column, in the spellings the format allows *)
PROCEDURE GEN_NAN;
CONST SP :ARRAY [0..7] OF STRING[4] = ('NaN', 'Nan', 'nan', 'Inf', '+Inf', 'inf', '-Inf', '-INF');
VAR I, GRP, V :INTEGER;
    MK, RK, ALT :REALFELD;
BEGIN
  FOR GRP := 1 TO 2 DO
    FOR I := 1 TO N DO
      FOR V := 0 TO 7 DO
      BEGIN
        IF V MOD 2 = 1 THEN CONTINUE;
        (* VTRAN *)
        RAND_MK (MK);
        OLD_OAT_RAND (ALT);
        SPELL[GRP, I] := SP[(V + I + GRP) MOD 8];
        WRITE_V ('nan', 1, MK, ALT);
        (* RTRAN *)
        RAND_MK (MK);
        IF NOT POSE (MK, RK) THEN CONTINUE;
        RAND_EXT (RK);
        PERTURB (MK, 0.01, ALT);
        SPELL[GRP, I] := SP[(V + I + GRP + 3) MOD 8];
        WRITE_R ('nan', 1, RK, ALT);
      END;
END;

PROCEDURE GEN_KIN;
CONST KINS :ARRAY [1..14] OF INT64 = (0, -1, 11, 127, -128, 2, 10, 128, -129, 1000,
                                      32767, -32768, HIGH (INT64), LOW (INT64));
VAR I, J :INTEGER;
    MK, RK, ALT :REALFELD;
BEGIN
  FOR I := 1 TO 14 DO
    FOR J := 1 TO 2 DO
    BEGIN
      RAND_MK (MK);
      OLD_OAT_RAND (ALT);
      WRITE_V ('kin', KINS[I], MK, ALT);
      IF NOT POSE (MK, RK) THEN CONTINUE;
      RAND_EXT (RK);
      PERTURB (MK, 0.01, ALT);
      WRITE_R ('kin', KINS[I], RK, ALT);
    END;
END;

(* External axes: zeros, signed zeros, big and tiny values                  *)
PROCEDURE GEN_EXT;
CONST VALS :ARRAY [0..7] OF REAL = (0.0, -0.0, 1.0E6, -1.0E6, 1.0E-300, -123.456, 7.5E-9, 36000.0);
VAR I, J :INTEGER;
    MK, RK, ALT :REALFELD;
BEGIN
  IF N <= 6 THEN EXIT;
  FOR I := 1 TO 60 DO
  BEGIN
    RAND_MK (MK);
    FOR J := 7 TO N DO MK[J] := VALS[(I + J) MOD 8];
    IF NOT POSE (MK, RK) THEN CONTINUE;
    OLD_OAT_NEAR (RK, FALSE, ALT);
    FOR J := 7 TO N DO ALT[J] := VALS[(I + 2*J) MOD 8];
    WRITE_V ('ext', 1, MK, ALT);
    FOR J := 7 TO N DO RK[J] := VALS[(I + 3*J) MOD 8];
    PERTURB (MK, 0.01, ALT);
    FOR J := 7 TO N DO ALT[J] := VALS[(I + J + 1) MOD 8];
    WRITE_R ('ext', 1, RK, ALT);
  END;
END;

(* RTRAN with old values far from the answer (issue 9): every axis of the    *)
(* old MK within +-20 deg (o20) or +-90 deg (o90) of the joints, or the MK  *)
(* of independent random joints in the same ranges (ouni)                   *)
PROCEDURE GEN_FAR_OLD;
VAR I, J, S :INTEGER;
    MK, RK, ALT :REALFELD;
    G :ARRAY [0..5] OF REAL;
    CAT :ANSISTRING;
BEGIN
  FOR S := 1 TO 3 DO
    FOR I := 1 TO NFAR DO
    BEGIN
      RAND_MK (MK);
      IF NOT POSE (MK, RK) THEN CONTINUE;
      RAND_EXT (RK);
      ZERO (ALT);
      CASE S OF
        1 : BEGIN
              CAT := 'o20';
              FOR J := 1 TO 6 DO ALT[J] := MK[J] + UNI (-20.0, 20.0);
            END;
        2 : BEGIN
              CAT := 'o90';
              FOR J := 1 TO 6 DO ALT[J] := MK[J] + UNI (-90.0, 90.0);
            END;
        ELSE
            BEGIN
              CAT := 'ouni';
              RAND_G (G, 0.0);
              MK_OF_G (G, ALT);
            END;
      END;
      RAND_EXT (ALT);
      WRITE_R (CAT, 1, RK, ALT);
    END;
END;

(*--------------------------------------------------------------------------*)
(* The every-solution file MD_all.csv (RTRANP35_ALL; t35_golden all): the    *)
(* RTRAN input format. A pose is kept only if its answer is defined well    *)
(* below the golden tolerance: nudging the old MK by +-NUDGE_BIG_DEG and the *)
(* pose by one ulp (POSE_NUDGE), and solving to TOL_FINE_MM, give the same  *)
(* count, the same configuration bytes in the same order and                *)
(* every MK within STABLE_DEG; no two neighbours of the sorted list are     *)
(* tied (criterion 5 of STABLE); and every solution has ABS(SIN G5) >=      *)
(* SIN5_MIN. Nearer the wrist singularity a solution polished from its      *)
(* closed-form start is fixed only to the rounding floor of the residual    *)
(* over the smallest singular value of its Jacobian (about L7*SIN G5) and   *)
(* SIN G5 again for G4 and G6: at G5 = 1.4E-3 rad the two implementations   *)
(* were measured 8.6E-9 degrees apart.                                      *)
(*--------------------------------------------------------------------------*)
VAR FA :TEXT;
    NA :LONGINT;
    BUFA :ARRAY [0..65535] OF CHAR;
    WHY_ALL :ARRAY [1..4] OF LONGINT;   (* nudges, fine solve, ties, G5    *)

FUNCTION SAME_ALL (NS :INTEGER; CONST A :TALLE_MK; CONST KA :TALLE_KFG;
                   NT :INTEGER; CONST B :TALLE_MK; CONST KB :TALLE_KFG) :BOOLEAN;
VAR K, I :INTEGER;
BEGIN
  SAME_ALL := FALSE;
  IF NS <> NT THEN EXIT;
  FOR K := 1 TO NS DO
  BEGIN
    IF KA[K] <> KB[K] THEN EXIT;
    FOR I := 1 TO 6 DO
      IF NOT (ABS (A[K][I] - B[K][I]) <= STABLE_DEG) THEN EXIT;
  END;
  SAME_ALL := TRUE;
END;

FUNCTION ALL_STABLE (CONST RK, ALT :REALFELD; CHECK_G5 :BOOLEAN) :BOOLEAN;
VAR A0, A1 :TALLE_MK;
    K0, K1 :TALLE_KFG;
    N0, N1, K, I :INTEGER;
    R1, ALT1 :REALFELD;
    L :TLIMITS35;
BEGIN
  ALL_STABLE := FALSE;
  N0 := RTRANP35_ALL (RK, ALT, A0, K0, 1);
  FOR K := 0 TO 3 DO
  BEGIN
    R1 := RK;
    ALT1 := ALT;
    IF K < 2 THEN
      FOR I := 1 TO 6 DO ALT1[I] := ALT[I] + (2*K - 1) * NUDGE_BIG_DEG
    ELSE POSE_NUDGE (RK, 2*K - 5, R1);
    N1 := RTRANP35_ALL (R1, ALT1, A1, K1, 1);
    IF NOT SAME_ALL (N0, A0, K0, N1, A1, K1) THEN BEGIN INC (WHY_ALL[1]); EXIT; END;
  END;
  L := LIM0;
  L.TOL_POS := TOL_FINE_MM;
  L.MAX_ITER := MAX_ITER_LIMIT;
  IF SET_LIMITS35 (L, 1) <> 0 THEN FAIL ('t35_points: SET_LIMITS35 failed');
  N1 := RTRANP35_ALL (RK, ALT, A1, K1, 1);
  IF SET_LIMITS35 (LIM0, 1) <> 0 THEN FAIL ('t35_points: SET_LIMITS35 failed');
  IF NOT SAME_ALL (N0, A0, K0, N1, A1, K1) THEN BEGIN INC (WHY_ALL[2]); EXIT; END;
  FOR K := 1 TO N0 - 1 DO
    IF NOT UNTIED (A0[K], A0[K + 1], ALT) THEN BEGIN INC (WHY_ALL[3]); EXIT; END;
  IF CHECK_G5 THEN
  WITH TRAFO_GLOBAL[1] DO
    FOR K := 1 TO N0 DO
      IF NOT (ABS (SIN_R (PM_1 * (A0[K][5] + KOPPL.F1*A0[K][4]) * DEG_TO_RAD)) >= SIN5_MIN) THEN
        BEGIN
          INC (WHY_ALL[4]);
          EXIT;
        END;
  ALL_STABLE := TRUE;
END;

PROCEDURE WRITE_A (CONST CAT :ANSISTRING; CONST RK, MK_ALT :REALFELD; CHECK_G5 :BOOLEAN);
BEGIN
  IF NOT ALL_STABLE (RK, MK_ALT, CHECK_G5) THEN
    BEGIN
      COUNT_DROP (CAT);
      EXIT;
    END;
  WRITELN (FA, ROW_TEXT (NEXT_ID (CAT), 1, RK, MK_ALT));
  INC (NA);
END;

(* NALL random poses (old MK exact: all0, within +-20 deg: all20, random     *)
(* joints: alluni), and poses near the singular sets (allsg): the stretched *)
(* or folded arm 1E-4..1E-2 rad away, G5 = +-1E-2..5E-2 rad (see SIN5_MIN)  *)
PROCEDURE GEN_ALL;
VAR I, J :INTEGER;
    MK, RK, ALT :REALFELD;
    G :ARRAY [0..5] OF REAL;
    CAT :ANSISTRING;
BEGIN
  FOR I := 1 TO NALL DO
  BEGIN
    RAND_MK (MK);
    IF NOT POSE (MK, RK) THEN CONTINUE;
    RAND_EXT (RK);
    CASE I MOD 3 OF
      0 : BEGIN
            CAT := 'all0';
            ALT := MK;
          END;
      1 : BEGIN
            CAT := 'all20';
            ALT := MK;
            FOR J := 1 TO 6 DO ALT[J] := MK[J] + UNI (-20.0, 20.0);
          END;
      ELSE
          BEGIN
            CAT := 'alluni';
            ZERO (ALT);
            RAND_G (G, 0.0);
            MK_OF_G (G, ALT);
          END;
    END;
    RAND_EXT (ALT);
    WRITE_A (CAT, RK, ALT, TRUE);
  END;
  FOR I := 1 TO 150 DO
  BEGIN
    RAND_G (G, 0.2);
    CASE I MOD 3 OF
      0 : G[2] := PI_HALBE_D - TRAFO_GLOBAL[1].GAMMA + SIGNR * LOGUNI (1.0E-4, 1.0E-2);
      1 : G[2] := -PI_HALBE_D - TRAFO_GLOBAL[1].GAMMA + SIGNR * LOGUNI (1.0E-4, 1.0E-2);
      ELSE G[4] := SIGNR * LOGUNI (1.0E-2, 5.0E-2);
    END;
    ZERO (MK);
    MK_OF_G (G, MK);
    RAND_EXT (MK);
    IF NOT POSE (MK, RK) THEN CONTINUE;
    RAND_EXT (RK);
    PERTURB (MK, 20.0 * DEG_TO_RAD, ALT);
    WRITE_A ('allsg', RK, ALT, TRUE);
  END;
END;

(*--------------------------------------------------------------------------*)
(* Issue 16: poses on the singular sets and beside them (docs/kinematics.md, *)
(* "The singular sets"), from near and far old values. s1z: the tool axis   *)
(* vertical (up or down) with the flange on axis 1 at a round height and a  *)
(* round turn O; s1n: the same flange moved 1E-9, 1E-6 or 1E-3 MM sideways.  *)
(* s5z: G5 = 0 from far old values (w5z has near ones); s5n: G5 = +-1E-9,    *)
(* 1E-6 or 1E-3 degrees. s2z: both (axes 1, 4 and 6 in line: G2 + G3 =      *)
(* +-90 degrees with W on axis 1, G5 = 0); s2n: its pose moved 1E-9, 1E-6    *)
(* or 1E-3 MM along RKS x. Near old values are RTRAN's answer from far ones, *)
(* perturbed as PERTURB does; far ones uniform in +-180 degrees. Every      *)
(* fourth pose also goes to the every-solution file (without the G5 filter). *)
(*--------------------------------------------------------------------------*)

(* The TCP of the flange frame F (robot-foot frame), old O, A, T = 0         *)
PROCEDURE RK_OF_FLANSCH (CONST F :THOMO_TRAMA; VAR RK :REALFELD);
VAR T :THOMO_TRAMA;
    O, A, TT :REAL;
    SING :BOOLEAN;
BEGIN
  ZERO (RK);
  WITH TRAFO_GLOBAL[1] DO
  BEGIN
    T := FRAME_MUL (FRAME_MUL (RKSYS, F), G_MATRIX);
    IF NOT OAT_FROM_ROT (T.ORI, 0.0, 0.0, 0.0, EPS_CA, O, A, TT, SING) THEN
      FAIL ('t35_points: OAT_FROM_ROT failed');
  END;
  RK[1] := T.POS.VEC[1];
  RK[2] := T.POS.VEC[2];
  RK[3] := T.POS.VEC[3];
  RK[4] := O * RAD_TO_DEG;
  RK[5] := A * RAD_TO_DEG;
  RK[6] := TT * RAD_TO_DEG;
END;

(* Old MK for a set pose RK: far (uniform +-180 degrees) or near            *)
PROCEDURE SET_OLD (CONST RK :REALFELD; NEAR :BOOLEAN; VAR ALT :REALFELD);
VAR M, R :REALFELD;
    I :INTEGER;
BEGIN
  ZERO (ALT);
  FOR I := 1 TO 6 DO ALT[I] := UNI (-180.0, 180.0);
  RAND_EXT (ALT);
  IF NEAR THEN
    BEGIN
      M := ALT;
      R := RK;
      RTRANP35 (R, M, 1);
      IF TRANS_ERR = 0 THEN PERTURB (M, RAND_AMP, ALT);
    END;
END;

PROCEDURE GEN_SETS;
CONST HS :ARRAY [0..5] OF REAL = (1400.0, 1500.0, 1600.0, 1700.0, 1800.0, 1900.0);
      OS :ARRAY [0..4] OF REAL = (0.0, 30.0, 90.0, 135.0, -45.0);
      DS :ARRAY [0..2] OF REAL = (1.0E-9, 1.0E-6, 1.0E-3);
VAR I :INTEGER;
    F :THOMO_TRAMA;
    RK, ALT, MK :REALFELD;
    G :ARRAY [0..5] OF REAL;
    T, S23, S2 :REAL;
    CAT :ANSISTRING;
BEGIN
  FOR I := 0 TO 119 DO
  BEGIN
    IF (I DIV 6) MOD 2 = 0 THEN T := PI_D ELSE T := 0.0;
    F.ORI := ROT_OAT (OS[(I DIV 12) MOD 5] * DEG_TO_RAD, 0.0, T);
    F.POS := VEC3 (0.0, 0.0, TRAFO_GLOBAL[1].ARM.L1 + HS[I MOD 6]);
    CAT := 's1z';
    IF I >= 60 THEN
      BEGIN
        F.POS.VEC[1] := DS[(I DIV 2) MOD 3];
        CAT := 's1n';
      END;
    RK_OF_FLANSCH (F, RK);
    RAND_EXT (RK);
    SET_OLD (RK, I MOD 2 = 0, ALT);
    WRITE_R (CAT, 1, RK, ALT);
    IF I MOD 4 = 0 THEN WRITE_A (CAT, RK, ALT, FALSE);
  END;
  FOR I := 0 TO 149 DO
  BEGIN
    RAND_G (G, 0.0);
    CAT := 's5z';
    G[4] := 0.0;
    IF I >= 60 THEN
      BEGIN
        G[4] := SIGNR * DS[(I DIV 2) MOD 3] * DEG_TO_RAD;
        CAT := 's5n';
      END;
    ZERO (MK);
    MK_OF_G (G, MK);
    RAND_EXT (MK);
    IF NOT POSE (MK, RK) THEN CONTINUE;
    RAND_EXT (RK);
    IF (I < 60) OR (I MOD 2 = 0) THEN SET_OLD (RK, FALSE, ALT)
    ELSE PERTURB (MK, RAND_AMP, ALT);
    WRITE_R (CAT, 1, RK, ALT);
    IF I MOD 4 = 0 THEN WRITE_A (CAT, RK, ALT, FALSE);
  END;
  FOR I := 0 TO 119 DO
  BEGIN
    RAND_G (G, 0.0);
    IF I MOD 2 = 0 THEN S23 := 1.0 ELSE S23 := -1.0;
    WITH TRAFO_GLOBAL[1].ARM DO S2 := (L3 - L4*S23)/L2;
    IF NOT (ABS (S2) < 1.0) THEN CONTINUE;
    G[1] := ATAN2_R (S2, SQRT (1.0 - S2*S2));
    IF (I DIV 2) MOD 2 = 1 THEN G[1] := PI_D - G[1];
    G[2] := S23 * PI_HALBE_D - G[1];
    G[4] := 0.0;
    ZERO (MK);
    MK_OF_G (G, MK);
    RAND_EXT (MK);
    IF NOT POSE (MK, RK) THEN CONTINUE;
    RAND_EXT (RK);
    CAT := 's2z';
    IF I >= 60 THEN
      BEGIN
        RK[1] := RK[1] + DS[(I DIV 4) MOD 3];
        CAT := 's2n';
      END;
    SET_OLD (RK, (I DIV 8) MOD 2 = 0, ALT);
    WRITE_R (CAT, 1, RK, ALT);
    IF I MOD 4 = 0 THEN WRITE_A (CAT, RK, ALT, FALSE);
  END;
END;

(* The input domain (domain.rs, code 14): every bounded column beyond its   *)
(* bound (the next double, log-uniform up to 1E308, the largest double),    *)
(* coupled joints beyond it while every MK is inside (coupled md only),     *)
(* and inside: exactly at the bounds (multi-turn old values at +-1E6 deg)   *)
(* and subnormals. The boundary rows are spelled, so that the stability    *)
(* test (which nudges by 1E-6 deg, over the bound) does not drop them.     *)
PROCEDURE GEN_DOMAIN;
CONST NEXT_ANG :REAL = 1000000.0000000001;    (* 1E6 + 1 ULP               *)
      NEXT_POS :REAL = 100000.00000000001;    (* 1E5 + 1 ULP               *)
      MAXD     :REAL = 1.7976931348623157E308;
      SUBN     :REAL = 4.9406564584124654E-324;
VAR I, J, S :INTEGER;
    MK, RK, ALT :REALFELD;
    BOUND, X :REAL;

  FUNCTION BEYOND (B, NEXT :REAL; K :INTEGER) :REAL;
  BEGIN
    CASE K MOD 4 OF
      0 : BEYOND := NEXT;
      1 : BEYOND := MAXD;
      ELSE BEYOND := B * LOGUNI (1.0000001, 1.0E302);
    END;
  END;

BEGIN
  FOR J := 1 TO 6 DO
    FOR S := 0 TO 3 DO
    BEGIN
      (* VTRAN: axis J beyond, then the old O/A/T J-3 beyond *)
      RAND_MK (MK);
      OLD_OAT_RAND (ALT);
      MK[J] := (1 - 2*(S MOD 2)) * BEYOND (ANGLE_MAX_DEG, NEXT_ANG, S);
      WRITE_V ('dom', 1, MK, ALT);
      IF J >= 4 THEN
        BEGIN
          RAND_MK (MK);
          OLD_OAT_RAND (ALT);
          ALT[J] := (1 - 2*(S MOD 2)) * BEYOND (ANGLE_MAX_DEG, NEXT_ANG, S + 1);
          WRITE_V ('dom', 1, MK, ALT);
        END;
      (* RTRAN: target column J beyond, then the old axis J beyond *)
      RAND_MK (MK);
      IF NOT POSE (MK, RK) THEN CONTINUE;
      RAND_EXT (RK);
      PERTURB (MK, 0.01, ALT);
      IF J <= 3 THEN BOUND := POS_MAX_MM ELSE BOUND := ANGLE_MAX_DEG;
      IF J <= 3 THEN X := BEYOND (BOUND, NEXT_POS, S) ELSE X := BEYOND (BOUND, NEXT_ANG, S);
      RK[J] := (1 - 2*(S MOD 2)) * X;
      WRITE_R ('dom', 1, RK, ALT);
      PERTURB (MK, 0.01, ALT);
      ALT[J] := (1 - 2*(S MOD 2)) * BEYOND (ANGLE_MAX_DEG, NEXT_ANG, S + 2);
      WRITE_R ('dom', 1, RK, ALT);
    END;
  (* coupled joint values beyond the bound, every MK inside it *)
  WITH TRAFO_GLOBAL[1].KOPPL DO
    IF ABS (F4) > 0.25 THEN
      FOR I := 1 TO 8 DO
      BEGIN
        RAND_MK (MK);
        MK[2] := 0.9 * ANGLE_MAX_DEG * (1 - 2*(I MOD 2));
        IF F4 < 0.0 THEN MK[3] := -MK[2] ELSE MK[3] := MK[2];
        OLD_OAT_RAND (ALT);
        WRITE_V ('dom', 1, MK, ALT);
        RAND_MK (MK);
        IF NOT POSE (MK, RK) THEN CONTINUE;
        RAND_EXT (RK);
        PERTURB (MK, 0.01, ALT);
        ALT[2] := 0.9 * ANGLE_MAX_DEG * (1 - 2*(I MOD 2));
        IF F4 < 0.0 THEN ALT[3] := -ALT[2] ELSE ALT[3] := ALT[2];
        WRITE_R ('dom', 1, RK, ALT);
      END;
  (* inside: each axis, and each old O/A/T, exactly at +-1E6 deg; the true *)
  (* joint a fraction of a degree inside, so RTRAN unwraps onto +-1E6 deg   *)
  FOR J := 1 TO 6 DO
    FOR S := 0 TO 1 DO
    BEGIN
      RAND_MK (MK);
      MK[J] := (1 - 2*S) * ANGLE_MAX_DEG;
      OLD_OAT_RAND (ALT);
      SPELL[1, J] := FLD (MK[J]);
      WRITE_V ('domin', 1, MK, ALT);
      RAND_MK (MK);
      IF NOT POSE (MK, RK) THEN CONTINUE;
      IF J >= 4 THEN
        BEGIN
          OLD_OAT_NEAR (RK, FALSE, ALT);
          ALT[J] := (1 - 2*S) * ANGLE_MAX_DEG;
          SPELL[2, J] := FLD (ALT[J]);
          WRITE_V ('domin', 1, MK, ALT);
        END;
      MK[J] := (1 - 2*S) * (ANGLE_MAX_DEG - UNI (0.0, 0.5));
      IF NOT POSE (MK, RK) THEN CONTINUE;
      RAND_EXT (RK);
      PERTURB (MK, 0.01, ALT);
      ALT[J] := (1 - 2*S) * ANGLE_MAX_DEG;
      SPELL[2, J] := FLD (ALT[J]);
      WRITE_R ('domin', 1, RK, ALT);
    END;
  (* inside: subnormal axes, old values and target columns *)
  FOR I := 1 TO 12 DO
  BEGIN
    RAND_MK (MK);
    MK[1 + I MOD 6] := SUBN * (1 - 2*(I MOD 2));
    OLD_OAT_RAND (ALT);
    ALT[4 + I MOD 3] := -SUBN;
    WRITE_V ('domin', 1, MK, ALT);
    IF NOT POSE (MK, RK) THEN CONTINUE;
    RAND_EXT (RK);
    PERTURB (MK, 0.01, ALT);
    ALT[1 + I MOD 6] := SUBN;
    WRITE_R ('domin', 1, RK, ALT);
  END;
END;

PROCEDURE HEADER (VAR F :TEXT; CONST A, B :ANSISTRING);
VAR S :ANSISTRING;
    I :INTEGER;
BEGIN
  S := 'id,kin';
  FOR I := 1 TO N DO S := S + ',' + A + INTTOSTR (I);
  FOR I := 1 TO N DO S := S + ',' + B + INTTOSTR (I);
  WRITELN (F, S);
END;

BEGIN
  SETEXCEPTIONMASK ([EXINVALIDOP, EXDENORMALIZED, EXZERODIVIDE, EXOVERFLOW,
                     EXUNDERFLOW, EXPRECISION]);
  IF PARAMCOUNT < 2 THEN FAIL ('usage: t35_points OUTDIR MD1.toml [MD2.toml ...]');
  OUTDIR := PARAMSTR (1);
  CLEAR_SPELL;
  FOR K := 2 TO PARAMCOUNT DO
  BEGIN
    MDPATH := PARAMSTR (K);
    MDNAME := CHANGEFILEEXT (EXTRACTFILENAME (MDPATH), '');
    LOAD_MD (MDPATH, 1, INFO);
    N := INFO.AXES;
    WITH TRAFO_GLOBAL[1] DO
    BEGIN
      LIM0.TOL_POS := TOL_POS;
      LIM0.EPS_WRIST := EPS_WRIST;
      LIM0.EPS_AXIS1 := EPS_AXIS1;
      LIM0.EPS_AXIS2 := EPS_AXIS2;
      LIM0.EPS_AUSGESTRECKT := EPS_AUSGESTRECKT;
      LIM0.EPS_EINGEKLAFFT := EPS_EINGEKLAFFT;
      LIM0.EPS_CA := EPS_CA;
      LIM0.MAX_ITER := MAX_ITER;
    END;
    STATE := SEED0 XOR FNV1A (MDNAME);
    NDROP := 0;
    FOR I := 1 TO 6 DO WHY[I] := 0;
    FOR I := 1 TO 4 DO WHY_ALL[I] := 0;
    NOT_NEAREST := 0;
    SEQ := 0;
    NV := 0;
    NR := 0;
    NA := 0;
    ASSIGN (FV, INCLUDETRAILINGPATHDELIMITER (OUTDIR) + MDNAME + '_vtran.csv');
    REWRITE (FV);
    SETTEXTBUF (FV, BUFV);
    ASSIGN (FR, INCLUDETRAILINGPATHDELIMITER (OUTDIR) + MDNAME + '_rtran.csv');
    REWRITE (FR);
    SETTEXTBUF (FR, BUFR);
    ASSIGN (FA, INCLUDETRAILINGPATHDELIMITER (OUTDIR) + MDNAME + '_all.csv');
    REWRITE (FA);
    SETTEXTBUF (FA, BUFA);
    HEADER (FV, 'mk', 'rk');
    HEADER (FR, 'rk', 'mk');
    HEADER (FA, 'rk', 'mk');

    GEN_RANDOM;
    GEN_WRIST;
    GEN_AXIS1;
    GEN_ARM (1.0, 'strz', 'strn', 150, 150, 1.0E-6, 1.0E-2);
    GEN_ARM (-1.0, 'fldz', 'fldn', 150, 150, 1.0E-6, 1.0E-2);
    IF ABS (TRAFO_GLOBAL[1].ARM.L2 - TRAFO_GLOBAL[1].L56) < 1.0E-9 THEN
      BEGIN
        GEN_ARM (-1.0, 'ax2z', 'ax2n', 150, 0, 1.0, 1.0);
        GEN_ARM (-1.0, 'ax2n', 'ax2n', 0, 100, 1.0E-11, 6.0E-11);
        GEN_ARM (-1.0, 'ax2n', 'ax2n', 0, 100, 1.0E-7, 1.0E-2);
      END;
    GEN_A90;
    GEN_UNWRAP;
    GEN_REACH;
    GEN_NAN;
    GEN_KIN;
    GEN_EXT;
    GEN_DOMAIN;
    GEN_FAR_OLD;
    GEN_ALL;
    GEN_SETS;

    CLOSE (FV);
    CLOSE (FR);
    CLOSE (FA);
    WRITE (MDNAME, ': ', NV, ' VTRAN rows, ', NR, ' RTRAN rows, ', NA,
           ' every-solution poses; unstable cases dropped:');
    FOR I := 1 TO NDROP DO WRITE (' ', DROP_CAT[I], ' ', DROP_N[I]);
    WRITELN;
    WRITELN ('  (why: code under +-', NUDGE_BIG_DEG:0:6, ' deg ', WHY[1], '; code or iterations under +-1E-11 deg ',
             WHY[2], '; MK under it ', WHY[3], '; fine solve ', WHY[4], '; pose nudge ', WHY[5],
             '; tie ', WHY[6], '; every solution: nudges ', WHY_ALL[1], ', fine solve ',
             WHY_ALL[2], ', ties ', WHY_ALL[3], ', G5 ', WHY_ALL[4], ')');
    IF NOT_NEAREST > 0 THEN
      WRITELN ('  WARNING: ', NOT_NEAREST, ' RTRAN results are not the nearest solution');
    (* the next file must not see this one's slot *)
    FILLCHAR (TRAFO_GLOBAL[1], SIZEOF (TTRAFO_GLOBAL), 0);
  END;
END.
