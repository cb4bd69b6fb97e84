(*============================================================================*)
(* t35_ffi_harness: the proof of the "Pascal-compatible ABI" of the Rust      *)
(* library librho3_trafo (crates/rho3-ffi, include/rho3_trafo.h).            *)
(*                                                                            *)
(*   make -C pascal_ref ffi-harness       (builds, links and runs it)         *)
(*   t35_ffi_harness [ROOT] [--points DIR]                                    *)
(*                                                                            *)
(* The Rust entry points are declared below as CDECL; EXTERNAL 'rho3_trafo'   *)
(* with the seed's own types from unit T35 (TTRAN, REALFELD, FTRAFO_GLOBAL,   *)
(* BYTE = -128..127), under other Pascal names (R_VTRANP35 = 'VTRANP35' ...), *)
(* and so is the Rust TRAFO_GLOBAL (R_TRAFO_GLOBAL). The Pascal reference    *)
(* (unit T35) runs in the same process:                                      *)
(*  1. BYTE passing: KIN = -1, 127, -128, 0, 11 give TRANS_ERR 8 on both      *)
(*     sides, KIN = 10 (never initialised) 9.                                *)
(*  2. TRAFO_INIT35 with the same TTRAN records on both sides, then every     *)
(*     field of TRAFO_GLOBAL[KIN] as the Rust library wrote it (read through *)
(*     the Pascal record type) against the Pascal TRAFO_INIT35's: a layout    *)
(*     slip cannot hide. Invalid TTRANs give 10 on both sides, slot kept.     *)
(*  3. Every machine-data file ROOT/fixtures/md/*.toml: loaded by the Rust    *)
(*     rho3_md_load_toml and by the reference's LOAD_MD, slots compared.      *)
(*  4. Every row of ROOT/fixtures/points/MD_vtran.csv and MD_rtran.csv goes   *)
(*     through R_VTRANP35/R_RTRANP35 and VTRANP35/RTRANP35: the same          *)
(*     TRANS_ERR (global and slot), numbers within 1E-9 (RK O, A, T modulo    *)
(*     360), on failure the output array unchanged on both sides.             *)
(*  5. ARC_TAN on edge inputs, and TRF_CNT counted alike.                     *)
(* Exit code 0 only if every check passed; 1 otherwise (2: usage, I/O).      *)
(*                                                                            *)
(* SYMBOL CLASH. Unit T35 defines the C symbols TRAFO_GLOBAL, TRANS_ERR,      *)
(* TRF_CNT, VTRANP35, RTRANP35, TRAFO_INIT35 and ARC_TAN itself (PUBLIC NAME), *)
(* which would bind the EXTERNAL declarations below to the Pascal code. The   *)
(* Makefile target therefore compiles without linking (-Cn), renames those    *)
(* symbols to PAS_<NAME> in the objects of the Pascal units (objcopy), and    *)
(* links against librho3_trafo.so. Pascal code calls the reference through    *)
(* its mangled names (T35_$$_VTRANP35...), which are not renamed; this        *)
(* program reaches the reference's globals only through P_TRAFO_GLOBAL,       *)
(* P_TRANS_ERR and P_TRF_CNT (EXTERNAL NAME 'PAS_...'), never through         *)
(* T35.TRAFO_GLOBAL: that name now belongs to the Rust library. Section 0     *)
(* checks at run time that the two sets of globals are distinct.              *)
(*                                                                            *)
(* FLOATING POINT. FPC unmasks the invalid, zero-divide and overflow traps;  *)
(* the reference needs them masked (NaN inputs, see t35_golden.pas), so they  *)
(* are masked at the start, for both sides, as firmware must do (docs/ffi.md).*)
(*============================================================================*)
PROGRAM T35_FFI_HARNESS;

{$PACKRECORDS C}

USES SYSUTILS, MATH, T35, T35_MATH, T35_IO;

CONST RLIB = 'rho3_trafo';

      TOL_INIT = 1.0E-12;      (* TRAFO_INIT35 fields, relative               *)
      MAX_PRINT = 20;

(*--- the Rust library, under other Pascal names ---------------------------*)
PROCEDURE R_VTRANP35 (VAR MK, RK :REALFELD; KIN :BYTE); CDECL;
  EXTERNAL RLIB NAME 'VTRANP35';
PROCEDURE R_RTRANP35 (VAR RK, MK :REALFELD; KIN :BYTE); CDECL;
  EXTERNAL RLIB NAME 'RTRANP35';
FUNCTION R_ARC_TAN (Z, N :REAL) :REAL; CDECL;
  EXTERNAL RLIB NAME 'ARC_TAN';
FUNCTION R_TRAFO_INIT35 (CONSTREF TRAN :TTRAN; KIN :BYTE) :INTEGER; CDECL;
  EXTERNAL RLIB NAME 'TRAFO_INIT35';
FUNCTION R_MD_LOAD_TOML (KIN :BYTE; PATH :PCHAR) :INTEGER; CDECL;
  EXTERNAL RLIB NAME 'rho3_md_load_toml';
FUNCTION R_TRANS_ERR_TEXT (CODE :INTEGER) :PCHAR; CDECL;
  EXTERNAL RLIB NAME 'rho3_trans_err_text';

VAR R_TRAFO_GLOBAL :FTRAFO_GLOBAL; EXTERNAL RLIB NAME 'TRAFO_GLOBAL';
    R_TRANS_ERR    :INTEGER;       EXTERNAL RLIB NAME 'TRANS_ERR';
    R_TRF_CNT      :INTEGER;       EXTERNAL RLIB NAME 'TRF_CNT';

(*--- the Pascal reference's globals, renamed by the Makefile --------------*)
    P_TRAFO_GLOBAL :FTRAFO_GLOBAL; EXTERNAL NAME 'PAS_TRAFO_GLOBAL';
    P_TRANS_ERR    :INTEGER;       EXTERNAL NAME 'PAS_TRANS_ERR';
    P_TRF_CNT      :INTEGER;       EXTERNAL NAME 'PAS_TRF_CNT';

VAR ROOT, POINTS_DIR :ANSISTRING;
    CHECKS_OK, CHECKS_BAD :LONGINT;
    CASES_OK, CASES_BAD :LONGINT;
    INIT_MAXDEV :REAL;

PROCEDURE CHECK (OK :BOOLEAN; CONST WHAT :ANSISTRING);
BEGIN
  IF OK THEN INC (CHECKS_OK)
  ELSE
    BEGIN
      INC (CHECKS_BAD);
      WRITELN ('FAIL check: ', WHAT);
    END;
END;

FUNCTION SAME_REAL (A, B :REAL) :BOOLEAN;   (* NaN = NaN, Inf = Inf *)
BEGIN
  IF ISNAN (A) OR ISNAN (B) THEN SAME_REAL := ISNAN (A) AND ISNAN (B)
  ELSE SAME_REAL := A = B;
END;

(* The same double, bit for bit (NaN = NaN).                                *)
FUNCTION SAME_BITS (P, R :REAL) :BOOLEAN;
BEGIN
  IF ISNAN (P) OR ISNAN (R) THEN SAME_BITS := ISNAN (P) AND ISNAN (R)
  ELSE SAME_BITS := COMPAREBYTE (P, R, SIZEOF (REAL)) = 0;
END;

FUNCTION SAME_FELD (CONST A, B :REALFELD) :BOOLEAN;  (* bit for bit *)
BEGIN
  SAME_FELD := COMPAREBYTE (A, B, SIZEOF (REALFELD)) = 0;
END;

FUNCTION F (X :REAL) :ANSISTRING;
BEGIN
  F := FMT_R (X);
END;

(*==========================================================================*)
(* 2. TRAFO_INIT35: the slot written by Rust against the Pascal one         *)
(*==========================================================================*)

VAR CMP_WHAT :ANSISTRING;
    CMP_OK :BOOLEAN;

PROCEDURE CR (CONST NAME :ANSISTRING; P, R :REAL);
VAR D :REAL;
BEGIN
  IF ISNAN (P) OR ISNAN (R) OR ISINFINITE (P) OR ISINFINITE (R) THEN
    BEGIN
      IF NOT SAME_REAL (P, R) THEN
        BEGIN
          WRITELN ('FAIL ', CMP_WHAT, ': ', NAME, ' Pascal ', F (P), ' Rust ', F (R));
          CMP_OK := FALSE;
        END;
      EXIT;
    END;
  D := ABS (P - R) / MAX (1.0, ABS (P));
  IF D > INIT_MAXDEV THEN INIT_MAXDEV := D;
  IF D > TOL_INIT THEN
    BEGIN
      WRITELN ('FAIL ', CMP_WHAT, ': ', NAME, ' Pascal ', F (P), ' Rust ', F (R));
      CMP_OK := FALSE;
    END;
END;

PROCEDURE CI (CONST NAME :ANSISTRING; P, R :INT64);
BEGIN
  IF P <> R THEN
    BEGIN
      WRITELN ('FAIL ', CMP_WHAT, ': ', NAME, ' Pascal ', P, ' Rust ', R);
      CMP_OK := FALSE;
    END;
END;

PROCEDURE CMP_MAT (CONST NAME :ANSISTRING; CONST P, R :TDREH_MATRIX);
VAR I, J :INTEGER;
BEGIN
  FOR I := 1 TO 3 DO
    FOR J := 1 TO 3 DO
      CR (NAME + '.MAT[' + INTTOSTR (I) + ',' + INTTOSTR (J) + ']', P.MAT[I, J], R.MAT[I, J]);
END;

PROCEDURE CMP_FRAME (CONST NAME :ANSISTRING; CONST P, R :THOMO_TRAMA);
VAR I :INTEGER;
BEGIN
  CMP_MAT (NAME + '.ORI', P.ORI, R.ORI);
  FOR I := 1 TO 3 DO CR (NAME + '.POS.VEC[' + INTTOSTR (I) + ']', P.POS.VEC[I], R.POS.VEC[I]);
END;

(* Every field T35 uses, by name, through the Pascal record declarations.   *)
PROCEDURE CMP_SLOT (CONST WHAT :ANSISTRING; KIN :INTEGER);
VAR I :INTEGER;
BEGIN
  CMP_WHAT := WHAT + ' TRAFO_GLOBAL[' + INTTOSTR (KIN) + ']';
  CMP_OK := TRUE;
  WITH P_TRAFO_GLOBAL[KIN] DO
  BEGIN
    CI ('SEMA_TRAFO', ORD (SEMA_TRAFO), ORD (R_TRAFO_GLOBAL[KIN].SEMA_TRAFO));
    CI ('DUMMY', DUMMY, R_TRAFO_GLOBAL[KIN].DUMMY);
    CI ('TRANS_ERR', TRANS_ERR, R_TRAFO_GLOBAL[KIN].TRANS_ERR);
    CI ('GK_ERR', GK_ERR, R_TRAFO_GLOBAL[KIN].GK_ERR);
    CI ('NULLPKT_GK_ADR', NULLPKT_GK_ADR, R_TRAFO_GLOBAL[KIN].NULLPKT_GK_ADR);
    CI ('ALTE_RK_ADR', ALTE_RK_ADR, R_TRAFO_GLOBAL[KIN].ALTE_RK_ADR);
    CMP_FRAME ('G_MATRIX', G_MATRIX, R_TRAFO_GLOBAL[KIN].G_MATRIX);
    CMP_FRAME ('IG_MATRIX', IG_MATRIX, R_TRAFO_GLOBAL[KIN].IG_MATRIX);
    CI ('AXANZ', AXANZ, R_TRAFO_GLOBAL[KIN].AXANZ);
    CI ('AIND', AIND, R_TRAFO_GLOBAL[KIN].AIND);
    CI ('AIND_M1', AIND_M1, R_TRAFO_GLOBAL[KIN].AIND_M1);
    FOR I := 1 TO MAX_ARMLANG DO
    BEGIN
      CR ('ARM.VEC[' + INTTOSTR (I) + ']', ARM.VEC[I], R_TRAFO_GLOBAL[KIN].ARM.VEC[I]);
      CR ('KOPPL.VEC[' + INTTOSTR (I) + ']', KOPPL.VEC[I], R_TRAFO_GLOBAL[KIN].KOPPL.VEC[I]);
    END;
    CR ('ARM.L5', ARM.L5, R_TRAFO_GLOBAL[KIN].ARM.L5);
    CR ('KOPPL.F3', KOPPL.F3, R_TRAFO_GLOBAL[KIN].KOPPL.F3);
    CR ('X0', X0, R_TRAFO_GLOBAL[KIN].X0);
    CR ('Y0', Y0, R_TRAFO_GLOBAL[KIN].Y0);
    CR ('Z0', Z0, R_TRAFO_GLOBAL[KIN].Z0);
    CR ('O10', O10, R_TRAFO_GLOBAL[KIN].O10);
    CR ('O20', O20, R_TRAFO_GLOBAL[KIN].O20);
    CR ('O30', O30, R_TRAFO_GLOBAL[KIN].O30);
    CR ('SICO.SIN1', SICO.SIN1, R_TRAFO_GLOBAL[KIN].SICO.SIN1);
    CR ('SICO.SIN2', SICO.SIN2, R_TRAFO_GLOBAL[KIN].SICO.SIN2);
    CR ('SICO.SIN3', SICO.SIN3, R_TRAFO_GLOBAL[KIN].SICO.SIN3);
    CR ('SICO.COS1', SICO.COS1, R_TRAFO_GLOBAL[KIN].SICO.COS1);
    CR ('SICO.COS2', SICO.COS2, R_TRAFO_GLOBAL[KIN].SICO.COS2);
    CR ('SICO.COS3', SICO.COS3, R_TRAFO_GLOBAL[KIN].SICO.COS3);
    CR ('SICO.WIN1', SICO.WIN1, R_TRAFO_GLOBAL[KIN].SICO.WIN1);
    CR ('SICO.WIN2', SICO.WIN2, R_TRAFO_GLOBAL[KIN].SICO.WIN2);
    CR ('SICO.WIN3', SICO.WIN3, R_TRAFO_GLOBAL[KIN].SICO.WIN3);
    CI ('GK_ERLAUBT', GK_ERLAUBT, R_TRAFO_GLOBAL[KIN].GK_ERLAUBT);
    CI ('RKS_ORI', RKS_ORI, R_TRAFO_GLOBAL[KIN].RKS_ORI);
    CI ('RKS_POS', RKS_POS, R_TRAFO_GLOBAL[KIN].RKS_POS);
    CI ('DUM2_BY4', DUM2_BY4, R_TRAFO_GLOBAL[KIN].DUM2_BY4);
    CMP_FRAME ('RKSYS', RKSYS, R_TRAFO_GLOBAL[KIN].RKSYS);
    CMP_FRAME ('I_RKSYS', I_RKSYS, R_TRAFO_GLOBAL[KIN].I_RKSYS);
    FOR I := 1 TO 6 DO
      CR ('RKSYS_VEC[' + INTTOSTR (I) + ']', RKSYS_VEC[I], R_TRAFO_GLOBAL[KIN].RKSYS_VEC[I]);
    CR ('RKS_SA', RKS_SA, R_TRAFO_GLOBAL[KIN].RKS_SA);
    CR ('RKS_CA', RKS_CA, R_TRAFO_GLOBAL[KIN].RKS_CA);
    CI ('RTYP', RTYP, R_TRAFO_GLOBAL[KIN].RTYP);
    (* case 34 *)
    CR ('L56', L56, R_TRAFO_GLOBAL[KIN].L56);
    CR ('L2Q', L2Q, R_TRAFO_GLOBAL[KIN].L2Q);
    CR ('L3Q', L3Q, R_TRAFO_GLOBAL[KIN].L3Q);
    CR ('L2_MAL_2', L2_MAL_2, R_TRAFO_GLOBAL[KIN].L2_MAL_2);
    CI ('PM_1', PM_1, R_TRAFO_GLOBAL[KIN].PM_1);
    CR ('EPS_LHW', EPS_LHW, R_TRAFO_GLOBAL[KIN].EPS_LHW);
    CR ('EPS_RELI', EPS_RELI, R_TRAFO_GLOBAL[KIN].EPS_RELI);
    CR ('EPS_EINGEKLAFFT', EPS_EINGEKLAFFT, R_TRAFO_GLOBAL[KIN].EPS_EINGEKLAFFT);
    CR ('EPS_AUSGESTRECKT', EPS_AUSGESTRECKT, R_TRAFO_GLOBAL[KIN].EPS_AUSGESTRECKT);
    CR ('TOL_POS', TOL_POS, R_TRAFO_GLOBAL[KIN].TOL_POS);
    CR ('EPS_WRIST', EPS_WRIST, R_TRAFO_GLOBAL[KIN].EPS_WRIST);
    CR ('EPS_AXIS1', EPS_AXIS1, R_TRAFO_GLOBAL[KIN].EPS_AXIS1);
    CR ('EPS_AXIS2', EPS_AXIS2, R_TRAFO_GLOBAL[KIN].EPS_AXIS2);
    CR ('EPS_CA', EPS_CA, R_TRAFO_GLOBAL[KIN].EPS_CA);
    CR ('GAMMA', GAMMA, R_TRAFO_GLOBAL[KIN].GAMMA);
    CR ('R_WRIST', R_WRIST, R_TRAFO_GLOBAL[KIN].R_WRIST);
    CI ('MAX_ITER', MAX_ITER, R_TRAFO_GLOBAL[KIN].MAX_ITER);
    CI ('IK_ITER', IK_ITER, R_TRAFO_GLOBAL[KIN].IK_ITER);
  END;
  CHECK (CMP_OK, CMP_WHAT + ': Rust and Pascal slots agree');
END;

(* The TTRAN of fixtures/md/piap120.toml, field by field.                   *)
FUNCTION PIAP120 :TTRAN;
VAR T :TTRAN;
BEGIN
  FILLCHAR (T, SIZEOF (T), 0);
  T.RTYP := 35;
  T.RESERV1_BYTE := 1;       (* PM_1  *)
  T.RESERV2_BYTE := 6;       (* AXANZ *)
  T.ACHS_LANG.L2 := 1150.0;
  T.ACHS_LANG.L3 := 350.0;
  T.ACHS_LANG.L4 := 41.0;
  T.ACHS_LANG.L5 := 1200.0;
  T.ACHS_LANG.L6 := 120.0;
  PIAP120 := T;
END;

(* Every option in use: PM_1 = -1, couplings, base, tool, 8 axes, L1, L7.   *)
FUNCTION FULL_TRAN :TTRAN;
VAR T :TTRAN;
BEGIN
  T := PIAP120;
  T.GK_ERLAUBT := 1;
  T.RESERV1_BYTE := -1;
  T.RESERV2_BYTE := 8;
  T.ACHS_LANG.L1 := 450.0;
  T.ACHS_LANG.L7 := 80.0;
  T.KOPPL_FAKTOR.F1 := 0.01;
  T.KOPPL_FAKTOR.F2 := -0.02;
  T.KOPPL_FAKTOR.F3 := 0.015;
  T.KOPPL_FAKTOR.F4 := 1.0;
  T.RK_OFFSET[1] := 1200.0;  T.RK_OFFSET[2] := -300.0;  T.RK_OFFSET[3] := 50.0;
  T.RK_OFFSET[4] := 30.0;    T.RK_OFFSET[5] := -5.0;    T.RK_OFFSET[6] := 2.0;
  T.FLANSCH_KORR[1] := 10.0; T.FLANSCH_KORR[2] := 0.0;  T.FLANSCH_KORR[3] := 210.0;
  T.FLANSCH_KORR[4] := 0.0;  T.FLANSCH_KORR[5] := 45.0; T.FLANSCH_KORR[6] := 90.0;
  T.RKS_ZUORD[1] := 3;
  FULL_TRAN := T;
END;

PROCEDURE INIT_BOTH (CONST WHAT :ANSISTRING; CONST T :TTRAN; KIN :BYTE; WANT :INTEGER);
VAR RC :INTEGER;
BEGIN
  P_TRANS_ERR := -1;
  R_TRANS_ERR := -1;
  TRAFO_INIT35 (T, KIN);
  RC := R_TRAFO_INIT35 (T, KIN);
  CHECK ((RC = WANT) AND (R_TRANS_ERR = WANT) AND (P_TRANS_ERR = WANT),
         WHAT + ': TRAFO_INIT35 KIN ' + INTTOSTR (KIN) + ' Rust ' + INTTOSTR (RC) + '/'
         + INTTOSTR (R_TRANS_ERR) + ', Pascal ' + INTTOSTR (P_TRANS_ERR) + ', want '
         + INTTOSTR (WANT));
  IF (KIN >= 1) AND (KIN <= MAX_KIN) THEN CMP_SLOT (WHAT, KIN);
END;

PROCEDURE CHECK_INIT;
VAR T :TTRAN;
BEGIN
  INIT_BOTH ('piap120', PIAP120, 2, TE_OK);
  CHECK (R_TRAFO_GLOBAL[2].RTYP = 35, 'Rust TRAFO_GLOBAL[2].RTYP = 35 read from Pascal');
  CHECK (ABS (R_TRAFO_GLOBAL[2].L56 - SQRT (41.0*41.0 + 1200.0*1200.0)) < 1E-12,
         'Rust L56 read from Pascal: ' + F (R_TRAFO_GLOBAL[2].L56));
  INIT_BOTH ('full', FULL_TRAN, 3, TE_OK);
  CHECK (R_TRAFO_GLOBAL[3].PM_1 = -1, 'Rust PM_1 = -1 read from Pascal');
  CHECK (R_TRAFO_GLOBAL[3].AXANZ = 8, 'Rust AXANZ = 8 read from Pascal');
  CHECK (R_TRAFO_GLOBAL[3].RKSYS.POS.VEC[1] = 1200.0, 'Rust RKSYS.POS read from Pascal');
  CHECK (R_TRAFO_GLOBAL[3].G_MATRIX.POS.V3 = 210.0, 'Rust G_MATRIX.POS read from Pascal');
  CHECK (ABS (R_TRAFO_GLOBAL[3].GAMMA - LM_ATAN2 (41.0, 1200.0)) < 1E-15,
         'Rust GAMMA read from Pascal');
  CHECK (R_TRAFO_GLOBAL[3].MAX_ITER = 30, 'Rust MAX_ITER read from Pascal');
  (* invalid records: 10 on both sides, slot 3 untouched on both sides *)
  T := FULL_TRAN; T.RESERV1_BYTE := 2;       INIT_BOTH ('PM_1 = 2', T, 3, TE_MASCHINENDATEN);
  T := FULL_TRAN; T.RTYP := 34;              INIT_BOTH ('RTYP = 34', T, 3, TE_MASCHINENDATEN);
  T := FULL_TRAN; T.RESERV2_BYTE := 21;      INIT_BOTH ('AXANZ = 21', T, 3, TE_MASCHINENDATEN);
  T := FULL_TRAN; T.ACHS_LANG.L8 := 1.0;     INIT_BOTH ('L8 = 1', T, 3, TE_MASCHINENDATEN);
  T := FULL_TRAN; T.ACHS_LANG.L2 := NAN;     INIT_BOTH ('L2 = NaN', T, 3, TE_MASCHINENDATEN);
  T := FULL_TRAN; T.KOPPL_FAKTOR.F5 := 1.0;  INIT_BOTH ('F5 = 1', T, 3, TE_MASCHINENDATEN);
  T := FULL_TRAN; T.FLANSCH_KORR[6] := INFINITY; INIT_BOTH ('tool Inf', T, 3, TE_MASCHINENDATEN);
  (* finite but beyond the documented domain: 14 on both sides, slot 3 untouched *)
  T := FULL_TRAN; T.ACHS_LANG.L2 := 1.0E300;  INIT_BOTH ('L2 = 1E300', T, 3, TE_DOMAENE);
  T := FULL_TRAN; T.ACHS_LANG.L7 := 100000.00000000001; INIT_BOTH ('L7 = 1E5 + 1 ulp', T, 3, TE_DOMAENE);
  T := FULL_TRAN; T.KOPPL_FAKTOR.F4 := -10.5; INIT_BOTH ('F4 = -10.5', T, 3, TE_DOMAENE);
  T := FULL_TRAN; T.RK_OFFSET[2] := -2.0E5;   INIT_BOTH ('base y = -2E5', T, 3, TE_DOMAENE);
  T := FULL_TRAN; T.FLANSCH_KORR[4] := 1.0E18; INIT_BOTH ('tool O = 1E18', T, 3, TE_DOMAENE);
  CHECK (R_TRAFO_GLOBAL[3].PM_1 = -1, 'a failed Rust TRAFO_INIT35 kept slot 3');
  INIT_BOTH ('KIN 11', PIAP120, 11, TE_KIN);
  INIT_BOTH ('KIN -1', PIAP120, -1, TE_KIN);
  (* a slot zeroed by the firmware is not initialised again *)
  FILLCHAR (P_TRAFO_GLOBAL[2], SIZEOF (TTRAFO_GLOBAL), 0);
  FILLCHAR (R_TRAFO_GLOBAL[2], SIZEOF (TTRAFO_GLOBAL), 0);
  FILLCHAR (P_TRAFO_GLOBAL[3], SIZEOF (TTRAFO_GLOBAL), 0);
  FILLCHAR (R_TRAFO_GLOBAL[3], SIZEOF (TTRAFO_GLOBAL), 0);
  WRITELN ('TRAFO_INIT35: max relative deviation of the slot fields ', F (INIT_MAXDEV));
END;

(*==========================================================================*)
(* 0. the two sets of globals are distinct; 1. BYTE passing                 *)
(*==========================================================================*)

PROCEDURE CHECK_DISTINCT;
BEGIN
  CHECK (POINTER (@R_TRAFO_GLOBAL) <> POINTER (@P_TRAFO_GLOBAL),
         'TRAFO_GLOBAL of Rust and of Pascal are distinct');
  CHECK (POINTER (@R_TRANS_ERR) <> POINTER (@P_TRANS_ERR), 'TRANS_ERR distinct');
  CHECK (POINTER (@R_TRF_CNT) <> POINTER (@P_TRF_CNT), 'TRF_CNT distinct');
  CHECK (SIZEOF (R_TRAFO_GLOBAL) = 11200, 'SIZEOF (FTRAFO_GLOBAL) = 11200');
  R_TRANS_ERR := -5;
  P_TRANS_ERR := -6;
  CHECK ((R_TRANS_ERR = -5) AND (P_TRANS_ERR = -6), 'TRANS_ERR globals independent');
  CHECK ((R_TRAFO_GLOBAL[1].RTYP = 0) AND (P_TRAFO_GLOBAL[1].RTYP = 0), 'slots start zeroed');
  CHECK (STRPAS (R_TRANS_ERR_TEXT (0)) = 'ok', 'rho3_trans_err_text (0)');
  CHECK (POS ('reach', STRPAS (R_TRANS_ERR_TEXT (2))) > 0, 'rho3_trans_err_text (2)');
END;

PROCEDURE KIN_BOTH (KIN :BYTE; WANT :INTEGER);
VAR MK, RK, MK0, RK0 :REALFELD;
    I :INTEGER;
BEGIN
  FOR I := 1 TO MAX_ACHS DO BEGIN MK[I] := I; RK[I] := -I; END;
  MK0 := MK;
  RK0 := RK;
  R_TRANS_ERR := -1;
  P_TRANS_ERR := -1;
  R_VTRANP35 (MK, RK, KIN);
  VTRANP35 (MK, RK, KIN);
  CHECK ((R_TRANS_ERR = WANT) AND (P_TRANS_ERR = WANT),
         'VTRANP35 KIN ' + INTTOSTR (KIN) + ': Rust ' + INTTOSTR (R_TRANS_ERR) + ', Pascal '
         + INTTOSTR (P_TRANS_ERR) + ', want ' + INTTOSTR (WANT));
  R_TRANS_ERR := -1;
  P_TRANS_ERR := -1;
  R_RTRANP35 (RK, MK, KIN);
  RTRANP35 (RK, MK, KIN);
  CHECK ((R_TRANS_ERR = WANT) AND (P_TRANS_ERR = WANT),
         'RTRANP35 KIN ' + INTTOSTR (KIN) + ': Rust ' + INTTOSTR (R_TRANS_ERR) + ', Pascal '
         + INTTOSTR (P_TRANS_ERR) + ', want ' + INTTOSTR (WANT));
  CHECK (SAME_FELD (MK, MK0) AND SAME_FELD (RK, RK0),
         'KIN ' + INTTOSTR (KIN) + ': no output written');
END;

PROCEDURE CHECK_BYTE_PASSING;
BEGIN
  KIN_BOTH (-1, TE_KIN);      (* $FF: sign-extended to -1, not 255 *)
  KIN_BOTH (127, TE_KIN);
  KIN_BOTH (-128, TE_KIN);
  KIN_BOTH (0, TE_KIN);
  KIN_BOTH (11, TE_KIN);
  KIN_BOTH (10, TE_NICHT_INIT);
  CHECK (R_TRAFO_GLOBAL[10].TRANS_ERR = TE_NICHT_INIT, 'Rust slot 10 TRANS_ERR = 9');
  CHECK (R_TRF_CNT = P_TRF_CNT, 'TRF_CNT counted alike: Rust ' + INTTOSTR (R_TRF_CNT)
         + ', Pascal ' + INTTOSTR (P_TRF_CNT));
END;

PROCEDURE CHECK_ARC_TAN;
CONST NZ = 14;
      ZS :ARRAY [1..NZ] OF REAL = (1.0, 1.0, -1.0, 0.0, 1.0, -1.0, 0.0, 1.0E-6, 1.0E-6,
                                   -2.5, 3.0, 1.0E-7, 1.0E300, -0.0);
      NS :ARRAY [1..NZ] OF REAL = (1.0, -1.0, -1.0, -1.0, 0.0, 0.0, 0.0, 1.0E-6, -1.0E-6,
                                   1.0E-6, -1.0E-6, 1.0E-7, 1.0E-300, -1.0);
VAR I :INTEGER;
    P, R :REAL;
BEGIN
  FOR I := 1 TO NZ DO
  BEGIN
    P := T35.ARC_TAN (ZS[I], NS[I]);
    R := R_ARC_TAN (ZS[I], NS[I]);
    (* both add the Double PI_ to libm's atan: bit for bit (README.md) *)
    CHECK (SAME_BITS (P, R), 'ARC_TAN (' + F (ZS[I]) + ', ' + F (NS[I]) + '): Pascal '
           + F (P) + ', Rust ' + F (R));
  END;
END;

(*==========================================================================*)
(* 3./4. machine data and the golden inputs                                 *)
(*==========================================================================*)

TYPE TNAMES = ARRAY OF ANSISTRING;

FUNCTION TOML_FILES (CONST DIR :ANSISTRING) :TNAMES;
VAR SR :TSEARCHREC;
    R :TNAMES;
    I, J :INTEGER;
    S :ANSISTRING;
BEGIN
  R := NIL;
  IF FINDFIRST (DIR + '/*.toml', FAANYFILE, SR) = 0 THEN
  BEGIN
    REPEAT
      SETLENGTH (R, LENGTH (R) + 1);
      R[HIGH (R)] := COPY (SR.NAME, 1, LENGTH (SR.NAME) - 5);
    UNTIL FINDNEXT (SR) <> 0;
    FINDCLOSE (SR);
  END;
  FOR I := 1 TO HIGH (R) DO        (* insertion sort *)
  BEGIN
    S := R[I];
    J := I - 1;
    WHILE (J >= 0) AND (R[J] > S) DO BEGIN R[J + 1] := R[J]; DEC (J); END;
    R[J + 1] := S;
  END;
  TOML_FILES := R;
END;

(* Loads MD into KIN 1 on both sides; the other slots are made uninitialised. *)
PROCEDURE LOAD_BOTH (CONST MD :ANSISTRING);
VAR INFO :TMD_INFO;
    RC, K :INTEGER;
BEGIN
  FOR K := 2 TO MAX_KIN DO
  BEGIN
    FILLCHAR (P_TRAFO_GLOBAL[K], SIZEOF (TTRAFO_GLOBAL), 0);
    FILLCHAR (R_TRAFO_GLOBAL[K], SIZEOF (TTRAFO_GLOBAL), 0);
  END;
  LOAD_MD (MD, 1, INFO);   (* the reference's TOML reader: TRAFO_INIT35 + SET_LIMITS35 *)
  RC := R_MD_LOAD_TOML (1, PCHAR (MD));
  CHECK (RC = TE_OK, MD + ': rho3_md_load_toml = ' + INTTOSTR (RC));
  CMP_SLOT (MD, 1);
END;

(* The reference and the Rust library compute with the same operations and the *)
(* same trigonometry (T35_MATH is libm's, issue 14): every result and every      *)
(* IK_ITER is compared for equality, bit for bit (NaN = NaN).                    *)
TYPE TSTATS = RECORD
       CASES, BAD, ITER_TOTAL, ITER_EQUAL, VALUES, DIFFER :LONGINT;
     END;


PROCEDURE RUN_POINTS (CONST PATH :ANSISTRING; IS_V :BOOLEAN; CONST LABEL_ :ANSISTRING);
VAR FIN :TEXT;
    LINE :ANSISTRING;
    FS :TFELDER;
    NF, N, I, LNO, PRINTED, P_ERR, R_ERR :INTEGER;
    KIN64 :INT64;
    KIN :BYTE;
    A, B, PA, PB, RA, RB :REALFELD;
    X :REAL;
    OK, HDR :BOOLEAN;
    ST :TSTATS;
BEGIN
  FILLCHAR (ST, SIZEOF (ST), 0);
  ASSIGN (FIN, PATH);
  SYSTEM.RESET (FIN);
  LNO := 0;
  N := 0;
  NF := 0;
  PRINTED := 0;
  HDR := TRUE;
  WHILE NOT EOF (FIN) DO
  BEGIN
    READLN (FIN, LINE);
    INC (LNO);
    LINE := TRIM (LINE);
    IF (LINE = '') OR (LINE[1] = '#') THEN CONTINUE;
    FS := SPLIT_CSV (LINE);
    FOR I := 0 TO HIGH (FS) DO FS[I] := TRIM (FS[I]);
    IF HDR THEN
      BEGIN
        HDR := FALSE;
        NF := LENGTH (FS);
        N := (NF - 2) DIV 2;
        IF (FS[0] <> 'id') OR (NF MOD 2 <> 0) OR (N < 6) OR (N > MAX_ACHS) THEN
          FAIL (PATH + ':' + INTTOSTR (LNO) + ': not a header id,kin,...');
        CONTINUE;
      END;
    IF LENGTH (FS) <> NF THEN FAIL (PATH + ':' + INTTOSTR (LNO) + ': field count');
    IF NOT PARSE_I64 (FS[1], KIN64) THEN FAIL (PATH + ':' + INTTOSTR (LNO) + ': kin');
    FILLCHAR (A, SIZEOF (A), 0);
    FILLCHAR (B, SIZEOF (B), 0);
    FOR I := 1 TO N DO
    BEGIN
      IF NOT PARSE_R (FS[1 + I], X) THEN FAIL (PATH + ':' + INTTOSTR (LNO) + ': number');
      A[I] := X;
      IF NOT PARSE_R (FS[1 + N + I], X) THEN FAIL (PATH + ':' + INTTOSTR (LNO) + ': number');
      B[I] := X;
    END;
    PA := A; PB := B; RA := A; RB := B;
    INC (ST.CASES);
    OK := TRUE;
    IF (KIN64 < -128) OR (KIN64 > 127) THEN
      BEGIN                       (* not a BYTE: no call on either side *)
        P_ERR := TE_KIN;
        R_ERR := TE_KIN;
      END
    ELSE
      BEGIN
        KIN := BYTE (KIN64);
        P_TRANS_ERR := -1;
        R_TRANS_ERR := -1;
        IF IS_V THEN
          BEGIN
            VTRANP35 (PA, PB, KIN);
            R_VTRANP35 (RA, RB, KIN);
          END
        ELSE
          BEGIN
            RTRANP35 (PA, PB, KIN);
            R_RTRANP35 (RA, RB, KIN);
          END;
        P_ERR := P_TRANS_ERR;
        R_ERR := R_TRANS_ERR;
        IF (KIN >= 1) AND (KIN <= MAX_KIN) THEN
          BEGIN
            IF (P_TRAFO_GLOBAL[KIN].TRANS_ERR <> P_ERR)
               OR (R_TRAFO_GLOBAL[KIN].TRANS_ERR <> R_ERR) THEN
              BEGIN
                WRITELN ('FAIL ', LABEL_, ' ', FS[0], ': slot TRANS_ERR differs from global');
                OK := FALSE;
              END;
            IF (NOT IS_V) AND (P_ERR = R_ERR) THEN
              BEGIN
                INC (ST.ITER_TOTAL);
                IF (P_ERR <> 0)
                   OR (P_TRAFO_GLOBAL[KIN].IK_ITER = R_TRAFO_GLOBAL[KIN].IK_ITER) THEN
                  INC (ST.ITER_EQUAL);
              END;
          END;
      END;
    IF P_ERR <> R_ERR THEN
      BEGIN
        IF PRINTED < MAX_PRINT THEN
          WRITELN ('FAIL ', LABEL_, ' ', FS[0], ' (kin ', KIN64, '): TRANS_ERR Pascal ', P_ERR,
                   ', Rust ', R_ERR, ' (', STRPAS (R_TRANS_ERR_TEXT (R_ERR)), ')');
        INC (PRINTED);
        OK := FALSE;
      END;
    IF NOT (SAME_FELD (PA, A) AND SAME_FELD (RA, A)) THEN
      BEGIN
        WRITELN ('FAIL ', LABEL_, ' ', FS[0], ': the input array was changed');
        OK := FALSE;
      END;
    IF ((P_ERR <> 0) AND NOT SAME_FELD (PB, B)) OR ((R_ERR <> 0) AND NOT SAME_FELD (RB, B)) THEN
      BEGIN
        WRITELN ('FAIL ', LABEL_, ' ', FS[0], ': failed, but the output array changed');
        OK := FALSE;
      END;
    FOR I := 1 TO N DO
    BEGIN
      INC (ST.VALUES);
      IF NOT SAME_BITS (PB[I], RB[I]) THEN
        BEGIN
          INC (ST.DIFFER);
          IF PRINTED < MAX_PRINT THEN
            WRITELN ('FAIL ', LABEL_, ' ', FS[0], ' (kin ', KIN64, ', TRANS_ERR ', P_ERR, '): ',
                     'column ', I, ' Pascal ', F (PB[I]), ', Rust ', F (RB[I]));
          INC (PRINTED);
          OK := FALSE;
        END;
    END;
    IF NOT OK THEN INC (ST.BAD);
  END;
  CLOSE (FIN);
  IF PRINTED > MAX_PRINT THEN
    WRITELN ('  ... ', PRINTED - MAX_PRINT, ' more mismatches in ', LABEL_);
  WRITELN (LABEL_, ': ', ST.CASES, ' cases, ', ST.BAD, ' mismatches; ', ST.VALUES,
           ' values, ', ST.DIFFER, ' not bit-identical');
  IF NOT IS_V THEN
    BEGIN
      WRITELN ('  ', LABEL_, ': IK_ITER equal in ', ST.ITER_EQUAL, ' of ', ST.ITER_TOTAL, ' rows');
      IF ST.ITER_EQUAL <> ST.ITER_TOTAL THEN
        BEGIN
          WRITELN ('FAIL ', LABEL_, ': ', ST.ITER_TOTAL - ST.ITER_EQUAL, ' IK_ITER differ');
          INC (ST.BAD);
        END;
    END;
  CASES_OK := CASES_OK + ST.CASES - ST.BAD;
  CASES_BAD := CASES_BAD + ST.BAD;
END;

PROCEDURE CHECK_GOLDEN_INPUTS;
VAR NAMES :TNAMES;
    I, K :INTEGER;
    MD, PTS, KIND :ANSISTRING;
    TOTAL :LONGINT;
BEGIN
  NAMES := TOML_FILES (ROOT + '/fixtures/md');
  CHECK (LENGTH (NAMES) > 0, 'machine-data files in ' + ROOT + '/fixtures/md');
  TOTAL := 0;
  FOR I := 0 TO HIGH (NAMES) DO
  BEGIN
    MD := ROOT + '/fixtures/md/' + NAMES[I] + '.toml';
    LOAD_BOTH (MD);
    FOR K := 0 TO 1 DO
    BEGIN
      IF K = 0 THEN KIND := 'vtran' ELSE KIND := 'rtran';
      PTS := POINTS_DIR + '/' + NAMES[I] + '_' + KIND + '.csv';
      IF NOT FILEEXISTS (PTS) THEN CONTINUE;
      LOAD_BOTH (MD);
      RUN_POINTS (PTS, K = 0, NAMES[I] + '_' + KIND);
      INC (TOTAL);
    END;
  END;
  IF TOTAL = 0 THEN
    BEGIN
      WRITELN ('FAIL golden inputs: no ', POINTS_DIR, '/MD_{vtran,rtran}.csv found');
      INC (CASES_BAD);
    END;
  CHECK (R_TRF_CNT = P_TRF_CNT, 'TRF_CNT after the golden inputs: Rust ' + INTTOSTR (R_TRF_CNT)
         + ', Pascal ' + INTTOSTR (P_TRF_CNT));
END;

VAR I :INTEGER;
BEGIN
  (* Both sides with the FPU traps masked: see the header comment. *)
  SETEXCEPTIONMASK ([EXINVALIDOP, EXDENORMALIZED, EXZERODIVIDE, EXOVERFLOW,
                     EXUNDERFLOW, EXPRECISION]);
  ROOT := '..';
  POINTS_DIR := '';
  I := 1;
  WHILE I <= PARAMCOUNT DO
  BEGIN
    IF (PARAMSTR (I) = '--points') AND (I < PARAMCOUNT) THEN
      BEGIN
        POINTS_DIR := PARAMSTR (I + 1);
        INC (I);
      END
    ELSE IF COPY (PARAMSTR (I), 1, 2) = '--' THEN
      FAIL ('usage: t35_ffi_harness [ROOT] [--points DIR]')
    ELSE ROOT := PARAMSTR (I);
    INC (I);
  END;
  IF POINTS_DIR = '' THEN POINTS_DIR := ROOT + '/fixtures/points';
  CHECKS_OK := 0; CHECKS_BAD := 0; CASES_OK := 0; CASES_BAD := 0;
  INIT_MAXDEV := 0.0;

  CHECK_DISTINCT;
  CHECK_BYTE_PASSING;
  CHECK_INIT;
  CHECK_ARC_TAN;
  CHECK_GOLDEN_INPUTS;

  WRITELN ('direct checks: ', CHECKS_OK, ' passed, ', CHECKS_BAD, ' failed');
  WRITELN ('golden inputs, Rust against Pascal: ', CASES_OK, ' passed, ', CASES_BAD, ' failed');
  WRITELN ('FPC harness: ', CHECKS_OK + CASES_OK, ' passed, ', CHECKS_BAD + CASES_BAD, ' failed');
  IF (CHECKS_BAD > 0) OR (CASES_BAD > 0) THEN HALT (1);
END.
