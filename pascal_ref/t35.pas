(*============================================================================*)
(* T35: Bosch rho3 transformation 35 (PIAP 120/150 kg robot), Pascal          *)
(* reference: the declarations of the Bosch e-mail (appendix 2 of the 1996    *)
(* PIAP report, shared/seed/000_9b998a29b8207d38.txt), ARC_TAN, and the       *)
(* skeletons VTRANP35 / RTRANP35 with their bodies filled in, plus            *)
(* TRAFO_INIT35 and SET_LIMITS35: the PIAP kinematics of the Rust core        *)
(* (crates/rho3-t35: frame.rs, dk.rs, ik.rs, trafo.rs), ported operation    *)
(* for operation, with its tolerances, iteration bound, branch rules and      *)
(* TRANS_ERR codes. The golden files of fixtures/golden come from this unit.  *)
(*                                                                            *)
(* Compiler: Free Pascal 3.2, DEFAULT mode (no $MODE), built with             *)
(*   fpc -Cr -Co ...   (see Makefile and README.md).                          *)
(* The seed's text is kept as verbatim as FPC 3.2 allows; every change is     *)
(* marked "T35-REF:" and listed in README.md, "Deviations from the seed   *)
(* text".                                                                     *)
(*                                                                            *)
(* ABI (t35-spec.md, par. 2): {$PACKRECORDS C}, REAL = Double (8 bytes),      *)
(* INTEGER = SmallInt (2), BYTE = -128..127 (1), WORD = -32768..32767 (2),   *)
(* BOOLEAN = 1 byte. The layout is pinned by crates/rho3-t35/src/layout.rs  *)
(* and checked by t35_layout.pas; this unit declares NO filler fields, every  *)
(* offset comes from C packing alone.                                         *)
(*============================================================================*)

(*-/A/-C/+D/+H/+I/+L/+O/-S/-T/-X/+W*)
(*T35-REF: the line above is the Bosch compiler's option comment; FPC reads   *)
(* it as a plain comment. The options FPC uses are in the Makefile.          *)

(*T35-REF: the seed's "PROGRAM T35 (INPUT,OUTPUT);" becomes a unit, so that   *)
(* the layout dump, the test programs and the later harness can use it.      *)
UNIT T35;

{$PACKRECORDS C}
{$GOTO ON}   (*T35-REF: the skeletons use LABEL 99 / GOTO 99 (default mode   *)
             (* rejects GOTO without this switch).                           *)

INTERFACE

CONST  GRAD_RAD_FAKTOR = 0.017453292; (* (2*PI)/360 *)
        RAD_GRAD_FAKTOR = 57.29577951; (* 360/(2*PI) *)
        GRAD_90          = 1.570796327; (* 1/2*PI *)
        GRAD_180         = 3.141592654; (* PI *)
        GRAD_360         = 6.283185307; (* 2*PI *)
        PI_              = 3.1415927;
        PI_HALBE         = 1.5707963;

        RESET           = 0;
        NICHT_AUFGETRETEN = 0;
        AUFGETRETEN      = 1000;
        EPS_M5           = 0.00001; (*RECHENUNGENAUIGKEIT*)

        MAX_ACHS        = 20;
        MAX_ARMLANG      = 8; (*MAX-ANZ/KIN VON ARMLAENGEN IN TRAFO*)
        MAX_KIN          = 10;

(*T35-REF: untyped real constants are EXTENDED (10 bytes) in FPC 3.2 on      *)
(* x86-64 (SizeOf(PI_) = 10), as in the seed's compiler an untyped constant *)
(* has the widest real type. Kept so: see README.md, "Floating point".       *)

TYPE
        (*T35-REF: REAL pinned to Double (t35-spec.md par. 2). FPC's own REAL  *)
        (* is Double on x86-64 already; the declaration makes it explicit and *)
        (* portable, the $IF below proves it.                                 *)
        REAL            = DOUBLE;

        BYTE            = -128..127;
        WORD            = -32768..32767;
        BYTEFELD        = ARRAY [1..MAX_ACHS] OF BYTE;
        KORRFELD        = ARRAY [1..6] OF REAL;
        RAUMFELD        = ARRAY [1..6] OF REAL;

REALFELD      = ARRAY [1..MAX_ACHS]      OF REAL;

TDREH_MATRIX= RECORD CASE BYTE OF
  0 : (MAT          :ARRAY[1..3,1..3] OF REAL);
  1 : (E11,E12,E13,
      E21,E22,E23,
      E31,E32,E33   :REAL);
  2 : (SIN1,SIN2,SIN3,
      COS1,COS2,COS3,
      WIN1,WIN2,WIN3   :REAL);
  3 : (DREH1_SIN,DREH2_SIN,DREH3_SIN,
      DREH1_COS,DREH2_COS,DREH3_COS,
      SCW1,SCW2,SCW3   :REAL);
END;

TPOS_VEKTOR= RECORD CASE BYTE OF
  0 : (VEC          :ARRAY[1..3] OF REAL);
  1 : (V1,V2,V3     :REAL);
  2 : (GR1,GR2,GR3  :REAL);
END;

TARM_VEKTOR= RECORD CASE BYTE OF
  0 : (VEC          :ARRAY[1..MAX_ARMLANG] OF REAL);
  1 : (L1,L2, L3, L4, L5, L6, L7, L8
      (*,L9,L10,L11,L12,L13,L14,L15,L16*) :REAL);
  2 : (F1,F2, F3, F4, F5, F6, F7, F8
      (*,F9,F10,F11,F12,F13,F14,F15,F16*) :REAL);
END;

THOMO_TRAMA= RECORD
  ORI :TDREH_MATRIX;
  POS :TPOS_VEKTOR;
END;

TTRAN= RECORD (*WIRD IN TMPP UND TDPP BENUTZT: NUR AUFWAERTS- *)
  RTYP :BYTE; (*KOMPATIBEL AENDERN!!! *)
  GK_ERLAUBT :BYTE;
  RESERV1_BYTE :BYTE; (*RESERVE*)     (*T35-REF: PROJECT USE: PM_1, +1 OR -1 *)
  RESERV2_BYTE :BYTE; (*RESERVE*)     (*T35-REF: PROJECT USE: AXANZ, 6..20   *)
  RK_OFFSET :RAUMFELD;
  FLANSCH_KORR :KORRFELD;
  ACHS_LANG :TARM_VEKTOR;
  KOPPL_FAKTOR :TARM_VEKTOR;
  RKS_ZUORD :ARRAY [1..6] OF BYTE;
  RESERVE :ARRAY [7..16] OF BYTE; (*RESERVE*)
END;

TTRAFO_GLOBAL=RECORD
  (*---- TRAFO-LINK-EXPORT-VARIABLE -----*)
  SEMA_TRAFO :BOOLEAN;
  DUMMY :WORD; (*RE_LI :TWOBI;*)
  TRANS_ERR :INTEGER;
  GK_ERR :INTEGER;
  SINCOS_EXPORT :TDREH_MATRIX;
  NULLPKT_GK_ADR :INTEGER;
  ALTE_RK_ADR :INTEGER;
  G_MATRIX:THOMO_TRAMA;
  IG_MATRIX :THOMO_TRAMA;

(*--- LOKALE TRAF0-LINK-VARIABLE -----*)
AXANZ :INTEGER;
AIND :INTEGER;
AIND_M1 :INTEGER;

ARM :TARM_VEKTOR;
KOPPL :TARM_VEKTOR;
X0,Y0,Z0,
O10,O20,O30 :REAL;
SICO :TDREH_MATRIX;
GK_ERLAUBT :BYTE;

RKS_ORI :BYTE;
RKS_POS :BYTE;
DUM2_BY4:BYTE;

RKSYS :THOMO_TRAMA;
I_RKSYS :THOMO_TRAMA;
RKSYS_VEC :KORRFELD;
RKS_SA :REAL;
RKS_CA :REAL;

CASE RTYP :BYTE OF (*--- RTYP-ABHAENGIGE VARIABLEN-DEF ---*)
  0 : (LOC_RESERVE :ARRAY[1..64] OF INTEGER);

  3 : (GANTRY :BYTEFELD;
      GANTRY_FAK:REALFELD);

  10,11,60,70,71,94 :
    (TOLERANZ :REAL; (*TOL-GRENZE FUER SINGULAERE STELLUNG*)
      KOPPLUNG_4_12 :REAL; (*KOPPLUNG MK4 MIT MK1,MK2 (INVERS) *)
      TOL_EINGEKLAFFT :REAL; (*TOL ARM 1,2 EINGEKLAFFT*)
      TOL_AUSGESTRECKT :REAL); (*TOL ARM 1,2 AUSGESTRECKT*)

  14,15,16,17 :
    (A02 :TDREH_MATRIX; (*LOC_RESERVE [1..9] *)
      MK_KOEFF :TDREH_MATRIX; (*LOC_RESERVE[10..18]*)
      INV_MK_KOEFF :TDREH_MATRIX; (*LOC_RESERVE[19..27]*)
      INV_A_MK4 :TDREH_MATRIX; (*LOC_RESERVE[28..36]*)
      MK_B :TPOS_VEKTOR); (*LOC_RESERVE[37..39]*)

  34:
    (L56 :REAL; (* L5+L6 *)          (*T35-REF: PIAP: SQRT(L4*L4+L5*L5)   *)
      L2Q :REAL; (* L2*L2 *)
      L3Q :REAL; (* L3*L3 *)          (*T35-REF: PIAP: L56*L56             *)
      L2_MAL_2 :REAL; (* 2*L2 *)
      PM_1 :BYTE; (* +1 ODER -1 WG. KUKA*)
      EPS_LHW :REAL; (*TOL LHW_QUAD*)
      EPS_RELI :REAL; (*TOL FUER RELI*)
      EPS_EINGEKLAFFT :REAL; (*TOL ARM 2,3 EINGEKLAFFT*)
      EPS_AUSGESTRECKT :REAL;          (*TOL ARM 2,3 AUSGESTRECKT*)
      (*T35-REF: PROJECT EXTENSION OF CASE 34, IN SPACE THE UNION LEAVES FREE *)
      (* (CASE 14..17 IS 312 BYTES); MIRRORED BY layout.rs TVAR_34.          *)
      TOL_POS :REAL;    (*IK STOP: TCP POSITION ERROR <= TOL_POS (MM)        *)
      EPS_WRIST :REAL;  (*ABS(SIN G5) <= EPS_WRIST: WRIST SINGULAR            *)
      EPS_AXIS1 :REAL;  (*WRIST POINT THIS NEAR AXIS 1: G1 KEPT (MM)          *)
      EPS_AXIS2 :REAL;  (*WRIST POINT THIS NEAR AXIS 2: TRANS_ERR 4 (MM)      *)
      EPS_CA :REAL;     (*ABS(COS A) <= EPS_CA: O,A,T SINGULAR                *)
      GAMMA :REAL;      (*ELBOW ANGLE OFFSET ATAN2(L4,L5) (RAD)               *)
      R_WRIST :REAL;    (*MAX. DISTANCE WRIST POINT - FLANGE, L7+2*L6 (MM)    *)
      MAX_ITER :INTEGER; (*ITERATION BOUND OF THE IK                          *)
      IK_ITER :INTEGER;  (*ITERATIONS USED BY THE LAST RTRAN                  *)
      ZERO_OFS :ARRAY [1..6] OF REAL); (*ACHS-NULLPUNKTE Z1..Z6 (RAD):     *)
                         (*G AUS MK+Z VOR DER KOPPLUNG, [zero] offset_deg     *)

  80,81,82 :
    (EINHEITS_GR :THOMO_TRAMA); (*GREIFER MIT EINHEITS-*)
    (*MATRIX ALS ORIENTIERUNG*)

  91,92,93 :
    (MK_RK_DEF :BYTE); (*KOORD-DEF. UEBER KOPPL.F1*)
    END;

FTRAFO_GLOBAL =ARRAY [1..MAX_KIN] OF TTRAFO_GLOBAL;

(*T35-REF: compile-time proof of the ABI of t35-spec.md par. 2 and of the    *)
(* sizes pinned in layout.rs. Field offsets are checked by t35_layout.pas.   *)
{$IF SIZEOF(REAL) <> 8}          {$ERROR REAL must be 8 bytes}         {$ENDIF}
{$IF SIZEOF(INTEGER) <> 2}       {$ERROR INTEGER must be 2 bytes}      {$ENDIF}
{$IF SIZEOF(BYTE) <> 1}          {$ERROR BYTE must be 1 byte}          {$ENDIF}
{$IF SIZEOF(WORD) <> 2}          {$ERROR WORD must be 2 bytes}         {$ENDIF}
{$IF SIZEOF(BOOLEAN) <> 1}       {$ERROR BOOLEAN must be 1 byte}       {$ENDIF}
{$IF SIZEOF(TDREH_MATRIX) <> 72} {$ERROR TDREH_MATRIX must be 72}      {$ENDIF}
{$IF SIZEOF(TPOS_VEKTOR) <> 24}  {$ERROR TPOS_VEKTOR must be 24}       {$ENDIF}
{$IF SIZEOF(TARM_VEKTOR) <> 64}  {$ERROR TARM_VEKTOR must be 64}       {$ENDIF}
{$IF SIZEOF(THOMO_TRAMA) <> 96}  {$ERROR THOMO_TRAMA must be 96}       {$ENDIF}
{$IF SIZEOF(TTRAN) <> 248}       {$ERROR TTRAN must be 248}            {$ENDIF}
{$IF SIZEOF(TTRAFO_GLOBAL) <> 1120} {$ERROR TTRAFO_GLOBAL must be 1120} {$ENDIF}
{$IF SIZEOF(FTRAFO_GLOBAL) <> 11200} {$ERROR FTRAFO_GLOBAL must be 11200} {$ENDIF}

(*T35-REF: TRAFO_GLOBAL, TRANS_ERR and TRF_CNT are exported under their      *)
(* Pascal names (t35-spec.md par. 2, "ABI"); the other globals stay local.   *)
VAR    TRAFO_GLOBAL    :FTRAFO_GLOBAL; PUBLIC NAME 'TRAFO_GLOBAL';
MK_FELD,RK_FELD    :REALFELD;
KIN        :BYTE;

I,J        :INTEGER;
TRF_CNT    :INTEGER; PUBLIC NAME 'TRF_CNT';   (*T35-REF: split from I,J  *)
TRANS_ERR  :INTEGER; PUBLIC NAME 'TRANS_ERR'; (* for the PUBLIC NAME     *)

(*T35-REF: the seed's "EXPORT FUNCTION": FPC has no EXPORT prefix; a unit    *)
(* exports by its INTERFACE, and the C symbol by CDECL + PUBLIC NAME.        *)
FUNCTION ARC_TAN (Z,N :REAL) :REAL; CDECL;

(*==========================================================================*)
(* T35-REF: PROJECT CONSTANTS OF THE KINEMATICS (t35-spec.md par. 2).       *)
(* Every float constant the kinematics uses is a TYPED Double constant:     *)
(* an untyped real constant is EXTENDED in FPC 3.2 and would make the whole *)
(* expression run on the x87 in 80 bits, while the Rust core computes in   *)
(* IEEE double (README.md, "Floating point"). The values are those of      *)
(* crates/rho3-t35/src/consts.rs and ik.rs, bit for bit (checked). The   *)
(* seed's truncated GRAD_* constants above stay for firmware compatibility *)
(* only; the kinematics does not use them.                                  *)
(*==========================================================================*)
{$WRITEABLECONST OFF}
CONST
  DEG_TO_RAD       :REAL = 1.7453292519943295E-2;   (* PI/180, full precision *)
  RAD_TO_DEG       :REAL = 5.7295779513082323E+001; (* 180/PI                 *)
  PI_D             :REAL = 3.1415926535897931;      (* PI as a Double         *)
  PI_HALBE_D       :REAL = 1.5707963267948966;      (* PI/2 as a Double       *)
  TAU_D            :REAL = 6.2831853071795862;      (* 2*PI as a Double       *)
  EPS_M5_D         :REAL = 1.0E-5;                  (* EPS_M5 as a Double     *)

  (* IK (ik.rs): forward-difference step 2^-23 rad, its sine and cosine      *)
  (* written out, the step limit, the start rule and the damping of the     *)
  (* least squares.                                                         *)
  FD_STEP_RAD      :REAL = 1.1920928955078125E-07;
  FD_SIN           :REAL = 1.1920928955078097E-07;
  FD_COS           :REAL = 0.9999999999999929;
  MAX_STEP_RAD     :REAL = 0.1;
  START_OLD_MAX_MM :REAL = 100.0;  (* START FROM THE OLD ARM ANGLES WHEN THEIR *)
                                   (* FLANGE IS THIS NEAR THE TARGET (MM)    *)
  DLS_LAMBDA_REL   :REAL = 1.0E-10;

  (* dk.rs small_sincos: SIN AND COS OF ABS(X) <= SMALL_ANGLE_MAX_RAD BY     *)
  (* THEIR TAYLOR POLYNOMIALS THROUGH X^13 AND X^14 (REMAINDER BELOW 1E-20)  *)
  (* AFTER A NEWTON STEP, INSTEAD OF SIN AND COS. THE COEFFICIENTS ARE THE   *)
  (* DOUBLES NEAREST 1/K! (Rust folds -1.0/6.0 etc. exactly; checked).       *)
  SMALL_ANGLE_MAX_RAD :REAL = 0.25;
  (* ik/newton.rs FAR_TURN_TRACE: RTRAN SKIPS ITS FAST PATH WHEN THE TRACE   *)
  (* OF R_OLD'*R IS BELOW THIS: THE OLD FLANGE MORE THAN 90 DEG FROM THE     *)
  (* TARGET ORIENTATION, WHERE THE CERTIFICATE PRACTICALLY NEVER HOLDS       *)
  FAR_TURN_TRACE :REAL = 1.0;
  SIN_K3   :REAL = -0.16666666666666666;
  SIN_K5   :REAL = 0.008333333333333333;
  SIN_K7   :REAL = -0.0001984126984126984;
  SIN_K9   :REAL = 2.7557319223985893E-06;
  SIN_K11  :REAL = -2.505210838544172E-08;
  SIN_K13  :REAL = 1.6059043836821613E-10;
  COS_K2   :REAL = -0.5;
  COS_K4   :REAL = 0.041666666666666664;
  COS_K6   :REAL = -0.001388888888888889;
  COS_K8   :REAL = 2.48015873015873E-05;
  COS_K10  :REAL = -2.755731922398589E-07;
  COS_K12  :REAL = 2.08767569878681E-09;
  COS_K14  :REAL = -1.1470745597729725E-11;

  (* Defaults of case 34 (consts.rs), set by TRAFO_INIT35.                  *)
  DEFAULT_TOL_POS          :REAL = 1.0E-9;   (* MM                          *)
  DEFAULT_EPS_WRIST        :REAL = 1.0E-10;  (* ON ABS(SIN G5)              *)
  DEFAULT_EPS_AXIS1        :REAL = 1.0E-11;  (* MM                          *)
  DEFAULT_EPS_AXIS2        :REAL = 1.0E-6;   (* MM                          *)
  DEFAULT_EPS_AUSGESTRECKT :REAL = 1.0E-12;  (* ON THE ELBOW SINE           *)
  DEFAULT_EPS_EINGEKLAFFT  :REAL = 1.0E-12;  (* ON THE ELBOW SINE           *)
  DEFAULT_EPS_LHW          :REAL = 1.0E-9;   (* MM*MM, UNUSED (CODE 5)      *)
  DEFAULT_EPS_CA           :REAL = 1.0E-14;  (* ON ABS(COS A)               *)
{$WRITEABLECONST ON}

CONST
  DEFAULT_MAX_ITER = 30;    (* OUTER ITERATIONS OF THE IK                    *)
  MAX_ITER_LIMIT   = 200;   (* LARGEST MAX_ITER MACHINE DATA MAY SET         *)
  MAX_ZERO_OFFSET_DEG = 180.0; (* LARGEST ABS. ZERO OFFSET (DEG), consts.rs   *)
  RTYP_T35         = 35;
  AXANZ_MIN        = 6;

  (* TRANS_ERR codes (crates/rho3-t35/src/error.rs, t35-spec.md par. 2)   *)
  TE_OK              = 0;
  TE_CA_QUAD         = 1;   (* VTRAN: CA_QUAD < -EPS_M5                     *)
  TE_AUSSER_REICHW   = 2;   (* RTRAN: WRIST POINT BEYOND REACH              *)
  TE_INNERE_GRENZE   = 3;   (* RTRAN: WRIST POINT INSIDE THE INNER LIMIT    *)
  TE_GELENK_2        = 4;   (* RTRAN: WRIST POINT ON AXIS 2                 *)
  TE_LHW_QUAD        = 5;   (* RTRAN: LHW_QUAD < -EPS_LHW, RESERVED         *)
  TE_KEINE_KONV      = 6;   (* RTRAN: IK NOT CONVERGED IN MAX_ITER          *)
  TE_NICHT_ENDLICH   = 7;   (* NAN OR INFINITE INPUT                        *)
  TE_KIN             = 8;   (* KIN OUTSIDE 1..MAX_KIN                       *)
  TE_NICHT_INIT      = 9;   (* SLOT NOT INITIALISED (RTYP <> 35)            *)
  TE_MASCHINENDATEN  = 10;  (* INVALID MACHINE DATA                         *)
  TE_DOMAENE         = 14;  (* FINITE INPUT OUTSIDE THE DOCUMENTED DOMAIN   *)
                            (* (11..13 ARE THE C ABI'S)                     *)
  (*T35-REF: project: the input domain (domain.rs), bounds inclusive       *)
  ANGLE_MAX_DEG      = 1.0E6;   (* EVERY ANGLE, ALSO COUPLED (DEGREES)      *)
  POS_MAX_MM         = 1.0E5;   (* EVERY POSITION AND LENGTH (MM)           *)
  KOPPL_MAX          = 10.0;    (* EVERY COUPLING FACTOR F1..F4             *)

TYPE
  (*T35-REF: project: the tolerances and the bound machine data may set    *)
  (* ([limits]), trafo.rs "Limits". Written by SET_LIMITS35.               *)
  TLIMITS35 = RECORD
    TOL_POS, EPS_WRIST, EPS_AXIS1, EPS_AXIS2,
    EPS_AUSGESTRECKT, EPS_EINGEKLAFFT, EPS_CA :REAL;
    MAX_ITER :INTEGER;
  END;
  (*T35-REF: project: the axis zero offsets of the machine data, degrees.   *)
  TZERO35 = ARRAY [1..6] OF REAL;

(*==========================================================================*)
(* The transformation (seed skeletons, bodies filled with the PIAP          *)
(* kinematics of crates/rho3-t35, operation for operation).               *)
(* T35-REF: "EXPORT PROCEDURE" -> CDECL + PUBLIC NAME (C symbol = name).    *)
(*==========================================================================*)
PROCEDURE VTRANP35 (VAR MK,RK :REALFELD; KIN :BYTE); CDECL;
PROCEDURE RTRANP35 (VAR RK,MK :REALFELD; KIN :BYTE); CDECL;
(*T35-REF: project's init entry point, TRAFO_INIT35(const TTRAN*, KIN).     *)
PROCEDURE TRAFO_INIT35 (CONSTREF TRAN :TTRAN; KIN :BYTE); CDECL;
(*T35-REF: project: [limits] of the machine data into case 34 of the slot.  *)
(* Returns 0, 8 (KIN), 9 (not initialised) or 10 (invalid); touches neither *)
(* TRANS_ERR nor, on failure, the slot (trafo.rs "set_limits").            *)
FUNCTION SET_LIMITS35 (CONSTREF LIM :TLIMITS35; KIN :BYTE) :INTEGER; CDECL;
(*T35-REF: project: [zero] offset_deg (degrees) into ZERO_OFS (rad) of case  *)
(* 34. Returns 0, 8, 9 or 10 (an offset not finite or beyond +-180 deg);     *)
(* touches neither TRANS_ERR nor, on failure, the slot (trafo.rs            *)
(* "set_zero_offsets").                                                     *)
FUNCTION SET_ZERO35 (CONSTREF Z :TZERO35; KIN :BYTE) :INTEGER; CDECL;

(*T35-REF: Pascal-only helpers of frame.rs, exported for the golden driver  *)
(* (tool given as nut, prec, obr) and the point generator. Not C symbols.   *)
FUNCTION FINITE_R (X :REAL) :BOOLEAN;
FUNCTION ROT_OAT (O, A, T :REAL) :TDREH_MATRIX;
FUNCTION ROT_ZXZ (NUT, PREC, OBR :REAL) :TDREH_MATRIX;
FUNCTION UNWRAP_NEAR (X, ALT :REAL) :REAL;
FUNCTION OAT_FROM_ROT (CONST R :TDREH_MATRIX; O_ALT, A_ALT, T_ALT, EPS :REAL;
                       VAR O, A, T :REAL; VAR SINGULAER :BOOLEAN) :BOOLEAN;

(*==========================================================================*)
(*T35-REF: project: the IK internals that the units T35_ALL (every solution *)
(* of a pose, ik/univariate.rs, all.rs, config.rs) and T35_NEAR (RTRAN's    *)
(* nearest solution, ik/certify.rs and trafo.rs) build on. Pascal only, no  *)
(* C symbols. The bodies are below, in the order of ik/newton.rs.           *)
(*==========================================================================*)
TYPE
  TSC123 = RECORD              (* dk.rs ArmSinCos: G2+G3 as the seed's S3/C3 *)
    S1, C1, S2, C2, S23, C23 :REAL;
  END;
  TGELENK = ARRAY [1..6] OF REAL;   (* G1..G6 (RAD)                          *)
  THAND = RECORD                  (* ik/newton.rs Wrist                    *)
    M :TDREH_MATRIX;              (* R3_6 = R0_3' * R                      *)
    VZ, S4, C4, S5, C5 :REAL;     (* VZ: SIGN OF SIN G5                    *)
    SINGULAER :BOOLEAN;           (* ABS(SIN G5) <= EPS_WRIST: G4 KEPT      *)
    U :TPOS_VEKTOR;               (* FLANGE MINUS W, ROBOT-FOOT FRAME (MM) *)
  END;
  TAUSW = RECORD                  (* ik/newton.rs Eval                     *)
    W :TPOS_VEKTOR;               (* WRIST POINT OF THE ARM ANGLES (MM)    *)
    A03 :TDREH_MATRIX;
    HAND :THAND;
    F :TPOS_VEKTOR;               (* FLANGE POSITION ERROR P0 - P (MM)     *)
  END;
  TIK = RECORD                    (* ik/newton.rs Problem                  *)
    ZIEL :THOMO_TRAMA;            (* TARGET FLANGE FRAME                   *)
    ALT :TGELENK;                 (* OLD G1..G6 (RAD)                      *)
    MIT_VZ :BOOLEAN;              (* WRIST FLIP HELD AT VZ (Some(VZ)), ELSE *)
    VZ :REAL;                     (* THE ONE NEAREST THE OLD VALUES (None) *)
    S4_ALT, C4_ALT, S5_ALT, S6_ALT, C6_ALT :REAL;
  END;
  TIK_LOESUNG = RECORD            (* ik/newton.rs IkSolution               *)
    GEL :TGELENK;                 (* G1..G6 (RAD), NOT YET UNWRAPPED        *)
    ITER :INTEGER;                (* OUTER ITERATIONS (RESIDUAL EVALUATIONS) *)
    FEHLER :REAL;                 (* FINAL FLANGE POSITION ERROR (MM)      *)
    JAC :TDREH_MATRIX;            (* JACOBIAN OF THE LAST STEP (MM/RAD)    *)
    JAC_DIST :REAL;               (* ITS DISTANCE FROM GEL (RAD); INFINITE *)
                                  (* WHEN THE START NEEDED NO STEP         *)
    JAC_VZ :REAL;                 (* THE WRIST FLIP JAC WAS FORMED WITH    *)
    JAC_ANALYTISCH :BOOLEAN;      (* JAC IS THE ANALYTIC ONE (ELSE BY      *)
                                  (* DIFFERENCES, IN THE SINGULAR BAND)    *)
    S5, C5 :REAL;                 (* SIN G5, COS G5 OF THE SOLUTION        *)
    RHO :REAL;                    (* ABS(RHO): W'S DISTANCE FROM AXIS 1 (MM) *)
  END;

FUNCTION SIN_R (X :REAL) :REAL;
FUNCTION COS_R (X :REAL) :REAL;
FUNCTION ATAN2_R (Y, X :REAL) :REAL;
FUNCTION FMAX_R (A, B :REAL) :REAL;
FUNCTION MAT_MUL (CONST A, B :TDREH_MATRIX) :TDREH_MATRIX;
FUNCTION MAT_TMUL (CONST A, B :TDREH_MATRIX) :TDREH_MATRIX;
FUNCTION MAT_VEC (CONST M :TDREH_MATRIX; CONST V :TPOS_VEKTOR) :TPOS_VEKTOR;
FUNCTION VEC3 (X, Y, Z :REAL) :TPOS_VEKTOR;
FUNCTION VEC_NORM (CONST V :TPOS_VEKTOR) :REAL;
FUNCTION VEC_ADD (CONST A, B :TPOS_VEKTOR) :TPOS_VEKTOR;
FUNCTION VEC_SUB (CONST A, B :TPOS_VEKTOR) :TPOS_VEKTOR;
FUNCTION KREUZ (CONST A, B :TPOS_VEKTOR) :TPOS_VEKTOR;
FUNCTION FRAME_MUL (CONST A, B :THOMO_TRAMA) :THOMO_TRAMA;
FUNCTION NORMALISE (X :REAL) :REAL;
FUNCTION ANG_DIST (X, Y :REAL) :REAL;
FUNCTION SC123 (G1, G2, G3 :REAL) :TSC123;
PROCEDURE SMALL_SINCOS (X :REAL; VAR S, C :REAL);
FUNCTION SC_GEDREHT (CONST SC :TSC123; CONST D :TPOS_VEKTOR; VAR AUS :TSC123) :BOOLEAN;
FUNCTION IK_PROBLEM (CONST ZIEL :THOMO_TRAMA; CONST ALT :TGELENK;
                     MIT_VZ :BOOLEAN; VZ :REAL) :TIK;
FUNCTION AUSWERTUNG (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                     CONST SC :TSC123) :TAUSW;
FUNCTION AUSW_GEDREHT (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                       CONST E :TAUSW; CONST SC :TSC123; ACHSE :INTEGER) :TPOS_VEKTOR;
FUNCTION JACOBI_BEI (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                     CONST Q :TPOS_VEKTOR; VAR ANALYTISCH :BOOLEAN) :TDREH_MATRIX;
FUNCTION NEWTON (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK; Q :TPOS_VEKTOR;
                 SC :TSC123; E :TAUSW; MAX_IT :INTEGER; VAR L :TIK_LOESUNG) :INTEGER;
FUNCTION AUSSER_REICHWEITE (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA) :BOOLEAN;
FUNCTION IK_LOESEN (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                    CONST ALT :TGELENK; VAR L :TIK_LOESUNG) :INTEGER;
FUNCTION IK_LOESEN_BEGRENZT (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                             CONST ALT :TGELENK; WEIT_AUSLASSEN :BOOLEAN;
                             VAR L :TIK_LOESUNG) :INTEGER;
FUNCTION ZU_MASCHINE (CONSTREF G :TTRAFO_GLOBAL; CONST GEL, G_ALT, MK_ALT :TGELENK) :TGELENK;
FUNCTION ACHSEN_IM_BEREICH (CONSTREF G :TTRAFO_GLOBAL; CONST MK :REALFELD) :BOOLEAN;
FUNCTION DOMAENE_RTRAN (CONSTREF G :TTRAFO_GLOBAL; CONST RK, MK :REALFELD) :BOOLEAN;

IMPLEMENTATION

(*T35-REF: RTRANP35 takes the nearest solution (issue 9) from unit T35_NEAR, *)
(* which builds on this unit's interface: a circular reference through this  *)
(* implementation section, which FPC allows.                                 *)
USES MATH, T35_MATH, T35_NEAR;

(*T35-REF: the seed's PI_ and PI_HALBE are untyped (EXTENDED) constants: in  *)
(* "ARCTAN (Z/N) + PI_" FPC would add in x87 extended precision and round   *)
(* once. The Rust core (arctan.rs) adds the Double PI_ = 3.1415927; these   *)
(* are the bits of exactly that Double (and of PI_HALBE = 1.5707963), so    *)
(* ARC_TAN rounds as Rust does. ARCTAN is T35_MATH's LM_ATAN (libm's atan). *)
CONST PI_BITS       :INT64 = $400921FB5A7ED197;   (* 3.1415927 *)
      PI_HALBE_BITS :INT64 = $3FF921FB4D12D84A;   (* 1.5707963 *)

(*-----*)
FUNCTION ARC_TAN (Z,N :REAL) :REAL; CDECL; PUBLIC NAME 'ARC_TAN';
(*-----*)
(*      *)
(*      ERMITTELT DEN 4-QUADRANTEN ARCUS-TANGENS IM BEREICH      *)
(*      -180 <= ARC_TAN <= 180      *)
(*      *)
(*-----*)

CONST EPS_ARC = 0.000001;   (*T35-REF: seed "NST" = OCR-truncated "CONST" *)

{2} BEGIN
  IF ABS(N) > EPS_ARC
  THEN
    {2.1} BEGIN
      IF N > 0.0
      THEN
        {2.1.1} BEGIN
          ARC_TAN := LM_ATAN (Z/N);
        {2.1.1} END
        ELSE
          {2.1.2} BEGIN
            IF Z > 0.0
            THEN
              {2.1.2.1} BEGIN
                ARC_TAN := LM_ATAN (Z/N) + FROM_BITS (PI_BITS);
              {2.1.2.1} END
              ELSE
                {2.1.2.2} BEGIN   (*T35-REF: seed ".1.2.2}": OCR lost "{2" *)
                  ARC_TAN := LM_ATAN (Z/N) - FROM_BITS (PI_BITS);
                {2.1.2.2} END;
            {2.1.2} END;
          {2.1} END
        ELSE
          {2.2} BEGIN
            IF ABS(Z) > EPS_ARC
            THEN
              {2.2.1} BEGIN
                IF Z > 0.0
                THEN ARC_TAN := FROM_BITS (PI_HALBE_BITS)
                ELSE ARC_TAN := -FROM_BITS (PI_HALBE_BITS)
              {2.2.1} END
              ELSE
                {2.2.2} BEGIN
                  ARC_TAN := 0.0;
                {2.2.2} END
            {2.2} END;
          {2} END;      (* VON ARC_TAN *)

(*==========================================================================*)
(* T35-REF: PROJECT HELPERS. The arithmetic of crates/rho3-t35/src/      *)
(* frame.rs and dk.rs, operation for operation and in the same order, in   *)
(* IEEE double (SSE2). SIN_R, COS_R and ATAN2_R are libm's sin, cos and     *)
(* atan2, ported to Pascal in unit T35_MATH (FPC's own SIN, COS, ARCTAN2 are *)
(* x87 instructions whose last bits depend on the CPU). SQRT of a Double is *)
(* a Double (sqrtsd). Matrices are TDREH_MATRIX (case 0, MAT[ZEILE,SPALTE]),*)
(* vectors TPOS_VEKTOR (case 0, VEC), frames THOMO_TRAMA.                   *)
(*==========================================================================*)

(* TSC123, TGELENK: see the interface (T35-REF: exported for T35_ALL).     *)

FUNCTION SIN_R (X :REAL) :REAL;
BEGIN
  SIN_R := LM_SIN (X);
END;

FUNCTION COS_R (X :REAL) :REAL;
BEGIN
  COS_R := LM_COS (X);
END;

FUNCTION ATAN2_R (Y, X :REAL) :REAL;
BEGIN
  ATAN2_R := LM_ATAN2 (Y, X);
END;

FUNCTION FINITE_R (X :REAL) :BOOLEAN;
BEGIN
  FINITE_R := NOT (ISNAN (X) OR ISINFINITE (X));
END;

(* Rust's f64::max: a NaN argument gives the other one.                     *)
FUNCTION FMAX_R (A, B :REAL) :REAL;
BEGIN
  IF ISNAN (A) THEN FMAX_R := B
  ELSE IF ISNAN (B) THEN FMAX_R := A
  ELSE IF A >= B THEN FMAX_R := A
  ELSE FMAX_R := B;
END;

(* libm::ceil on a Double. INT truncates exactly (x87 FRNDINT, chop).       *)
FUNCTION CEIL_R (X :REAL) :REAL;
VAR T :REAL;
BEGIN
  T := INT (X);
  IF T < X THEN T := T + 1.0;
  CEIL_R := T;
END;

FUNCTION MAT_MUL (CONST A, B :TDREH_MATRIX) :TDREH_MATRIX;   (* A*B        *)
VAR I, J :INTEGER;
    M :TDREH_MATRIX;
BEGIN
  FOR I := 1 TO 3 DO
    FOR J := 1 TO 3 DO
      M.MAT[I,J] := A.MAT[I,1]*B.MAT[1,J] + A.MAT[I,2]*B.MAT[2,J]
                  + A.MAT[I,3]*B.MAT[3,J];
  MAT_MUL := M;
END;

FUNCTION MAT_TMUL (CONST A, B :TDREH_MATRIX) :TDREH_MATRIX;  (* A'*B       *)
VAR I, J :INTEGER;
    M :TDREH_MATRIX;
BEGIN
  FOR I := 1 TO 3 DO
    FOR J := 1 TO 3 DO
      M.MAT[I,J] := A.MAT[1,I]*B.MAT[1,J] + A.MAT[2,I]*B.MAT[2,J]
                  + A.MAT[3,I]*B.MAT[3,J];
  MAT_TMUL := M;
END;

FUNCTION MAT_VEC (CONST M :TDREH_MATRIX; CONST V :TPOS_VEKTOR) :TPOS_VEKTOR;
VAR I :INTEGER;
    R :TPOS_VEKTOR;
BEGIN
  FOR I := 1 TO 3 DO
    R.VEC[I] := M.MAT[I,1]*V.VEC[1] + M.MAT[I,2]*V.VEC[2] + M.MAT[I,3]*V.VEC[3];
  MAT_VEC := R;
END;

FUNCTION MAT_TVEC (CONST M :TDREH_MATRIX; CONST V :TPOS_VEKTOR) :TPOS_VEKTOR;
VAR I :INTEGER;
    R :TPOS_VEKTOR;
BEGIN
  FOR I := 1 TO 3 DO
    R.VEC[I] := M.MAT[1,I]*V.VEC[1] + M.MAT[2,I]*V.VEC[2] + M.MAT[3,I]*V.VEC[3];
  MAT_TVEC := R;
END;

FUNCTION TRANSPOSE (CONST M :TDREH_MATRIX) :TDREH_MATRIX;
VAR I, J :INTEGER;
    R :TDREH_MATRIX;
BEGIN
  FOR I := 1 TO 3 DO
    FOR J := 1 TO 3 DO
      R.MAT[I,J] := M.MAT[J,I];
  TRANSPOSE := R;
END;

FUNCTION VEC3 (X, Y, Z :REAL) :TPOS_VEKTOR;
VAR R :TPOS_VEKTOR;
BEGIN
  R.VEC[1] := X; R.VEC[2] := Y; R.VEC[3] := Z;
  VEC3 := R;
END;

FUNCTION VEC_ADD (CONST A, B :TPOS_VEKTOR) :TPOS_VEKTOR;
BEGIN
  VEC_ADD := VEC3 (A.VEC[1] + B.VEC[1], A.VEC[2] + B.VEC[2], A.VEC[3] + B.VEC[3]);
END;

FUNCTION VEC_SUB (CONST A, B :TPOS_VEKTOR) :TPOS_VEKTOR;
BEGIN
  VEC_SUB := VEC3 (A.VEC[1] - B.VEC[1], A.VEC[2] - B.VEC[2], A.VEC[3] - B.VEC[3]);
END;

FUNCTION VEC_NORM (CONST V :TPOS_VEKTOR) :REAL;
BEGIN
  VEC_NORM := SQRT (V.VEC[1]*V.VEC[1] + V.VEC[2]*V.VEC[2] + V.VEC[3]*V.VEC[3]);
END;

(* Frame.mul: A*B                                                           *)
FUNCTION FRAME_MUL (CONST A, B :THOMO_TRAMA) :THOMO_TRAMA;
VAR R :THOMO_TRAMA;
    Q :TPOS_VEKTOR;
BEGIN
  R.ORI := MAT_MUL (A.ORI, B.ORI);
  Q := MAT_VEC (A.ORI, B.POS);
  R.POS := VEC_ADD (Q, A.POS);
  FRAME_MUL := R;
END;

(* Frame.inverse                                                            *)
FUNCTION FRAME_INV (CONST A :THOMO_TRAMA) :THOMO_TRAMA;
VAR R :THOMO_TRAMA;
    Q :TPOS_VEKTOR;
BEGIN
  R.ORI := TRANSPOSE (A.ORI);
  Q := MAT_VEC (R.ORI, A.POS);
  R.POS := VEC3 (-Q.VEC[1], -Q.VEC[2], -Q.VEC[3]);
  FRAME_INV := R;
END;

(* Rz(O)*Ry(A)*Rx(T), the RK orientation (RAD)                              *)
FUNCTION ROT_OAT (O, A, T :REAL) :TDREH_MATRIX;
VAR SO, CO, SA, CA, ST, CT :REAL;
    R :TDREH_MATRIX;
BEGIN
  SO := SIN_R (O); CO := COS_R (O);
  SA := SIN_R (A); CA := COS_R (A);
  ST := SIN_R (T); CT := COS_R (T);
  R.MAT[1,1] := CO*CA;
  R.MAT[1,2] := CO*SA*ST - SO*CT;
  R.MAT[1,3] := CO*SA*CT + SO*ST;
  R.MAT[2,1] := SO*CA;
  R.MAT[2,2] := SO*SA*ST + CO*CT;
  R.MAT[2,3] := SO*SA*CT - CO*ST;
  R.MAT[3,1] := -SA;
  R.MAT[3,2] := CA*ST;
  R.MAT[3,3] := CA*CT;
  ROT_OAT := R;
END;

(* Rz(NUT)*Rx(PREC)*Rz(OBR), the report's tool angles (RAD). Pascal's       *)
(* "-A*B" is -(A*B), Rust's "-a * b" is (-a)*b: the same Double.            *)
FUNCTION ROT_ZXZ (NUT, PREC, OBR :REAL) :TDREH_MATRIX;
VAR SN, CN, SP, CP, SO, CO :REAL;
    R :TDREH_MATRIX;
BEGIN
  SN := SIN_R (NUT);  CN := COS_R (NUT);
  SP := SIN_R (PREC); CP := COS_R (PREC);
  SO := SIN_R (OBR);  CO := COS_R (OBR);
  R.MAT[1,1] := CN*CO - SN*CP*SO;
  R.MAT[1,2] := -CN*SO - SN*CP*CO;
  R.MAT[1,3] := SN*SP;
  R.MAT[2,1] := SN*CO + CN*CP*SO;
  R.MAT[2,2] := -SN*SO + CN*CP*CO;
  R.MAT[2,3] := -CN*SP;
  R.MAT[3,1] := SP*SO;
  R.MAT[3,2] := SP*CO;
  R.MAT[3,3] := CP;
  ROT_ZXZ := R;
END;

(* X moved by whole turns to within +-PI of ALT: the skeleton's WHILE loops *)
(* "WHILE (X-ALT) > GRAD_180 DO X := X-GRAD_360" and their mirror, with the *)
(* number of turns computed in one step (frame.rs unwrap_near).             *)
FUNCTION UNWRAP_NEAR (X, ALT :REAL) :REAL;
VAR D :REAL;
BEGIN
  D := X - ALT;
  IF D > PI_D
  THEN UNWRAP_NEAR := X - CEIL_R ((D - PI_D) / TAU_D) * TAU_D
  ELSE IF D < -PI_D
    THEN UNWRAP_NEAR := X + CEIL_R ((-D - PI_D) / TAU_D) * TAU_D
    ELSE UNWRAP_NEAR := X;
END;

(* The skeleton's "*_NORM_ALT" loops: X to -PI..PI                          *)
FUNCTION NORMALISE (X :REAL) :REAL;
BEGIN
  NORMALISE := UNWRAP_NEAR (X, 0.0);
END;

(* Distance of two angles modulo a turn, 0..PI                              *)
FUNCTION ANG_DIST (X, Y :REAL) :REAL;
BEGIN
  ANG_DIST := ABS (UNWRAP_NEAR (X, Y) - Y);
END;

(* O, A, T (RAD) of R = Rz(O)*Ry(A)*Rx(T), chosen and unwrapped near the old *)
(* values (frame.rs oat_from_rot). FALSE is the skeleton's TRANS_ERR 1.     *)
FUNCTION OAT_FROM_ROT (CONST R :TDREH_MATRIX; O_ALT, A_ALT, T_ALT, EPS :REAL;
                       VAR O, A, T :REAL; VAR SINGULAER :BOOLEAN) :BOOLEAN;
VAR SA, CA, CA_QUAD, A_NORM_ALT, A_1, A_2, OO, AA, TT, W,
    VZ, SO, CO, CA_S, ST, CT :REAL;
BEGIN
  SA := -R.MAT[3,1];
  CA_QUAD := 1.0 - SA*SA;
  IF CA_QUAD < -EPS_M5_D
  THEN
    BEGIN                 (*ARBEITSRAUM-BESCHRAENKUNG: KEINE DREHMATRIX*)
      OAT_FROM_ROT := FALSE;
      EXIT;
    END;
  CA := SQRT (R.MAT[1,1]*R.MAT[1,1] + R.MAT[2,1]*R.MAT[2,1]);
  IF CA > EPS
  THEN
    BEGIN                 (* NORMALER FALL: CA<>0 *)
      A_NORM_ALT := NORMALISE (A_ALT);
      A_1 := ATAN2_R (SA, CA);
      (* ATAN2(SA, -CA) = +-PI - A_1, THE OTHER BRANCH, WITHOUT AN ATAN2 *)
      IF A_1 >= 0.0 THEN A_2 := PI_D - A_1 ELSE A_2 := -PI_D - A_1;
      IF ANG_DIST (A_1, A_NORM_ALT) <= ANG_DIST (A_2, A_NORM_ALT)
      THEN VZ := 1.0
      ELSE VZ := -1.0;
      IF VZ > 0.0 THEN AA := A_1 ELSE AA := A_2;
      OO := ATAN2_R (VZ*R.MAT[2,1], VZ*R.MAT[1,1]);
      (* T FOR EXACTLY THIS O AND A: RX(T) = (RZ(O)*RY(A))' * R *)
      SO := VZ*R.MAT[2,1] / CA;
      CO := VZ*R.MAT[1,1] / CA;
      CA_S := VZ*CA;
      ST := CO*SA*R.MAT[1,2] + SO*SA*R.MAT[2,2] + CA_S*R.MAT[3,2];
      CT := -SO*R.MAT[1,2] + CO*R.MAT[2,2];
      TT := ATAN2_R (ST, CT);
      SINGULAER := FALSE;
    END
  ELSE
    BEGIN                 (* SINGULAERER FALL: CA=0, O BLEIBT *)
      OO := O_ALT;
      IF SA > 0.0
      THEN
        BEGIN
          AA := PI_HALBE_D;
          W := ATAN2_R (R.MAT[1,2], R.MAT[2,2]);
          TT := OO + W;
        END
      ELSE
        BEGIN
          AA := -PI_HALBE_D;
          W := ATAN2_R (-R.MAT[1,2], R.MAT[2,2]);
          TT := W - OO;
        END;
      SINGULAER := TRUE;
    END;
  (*--- O,A,T IN DEN BEREICH VON O_ALT,A_ALT,T_ALT BRINGEN ---*)
  O := UNWRAP_NEAR (OO, O_ALT);
  A := UNWRAP_NEAR (AA, A_ALT);
  T := UNWRAP_NEAR (TT, T_ALT);
  OAT_FROM_ROT := TRUE;
END;

(*--------------------------------------------------------------------------*)
(* PIAP ARM, dk.rs. The DH table of t35-spec.md par. 2, expanded by hand.   *)
(*--------------------------------------------------------------------------*)

FUNCTION SC123 (G1, G2, G3 :REAL) :TSC123;
VAR R :TSC123;
    G23 :REAL;
BEGIN
  G23 := G2 + G3;
  R.S1 := SIN_R (G1);  R.C1 := COS_R (G1);
  R.S2 := SIN_R (G2);  R.C2 := COS_R (G2);
  R.S23 := SIN_R (G23); R.C23 := COS_R (G23);
  SC123 := R;
END;

(* dk.rs small_sincos: SIN AND COS OF ABS(X) <= SMALL_ANGLE_MAX_RAD, HORNER *)
PROCEDURE SMALL_SINCOS (X :REAL; VAR S, C :REAL);
VAR Z :REAL;
BEGIN
  Z := X*X;
  S := X*(1.0 + Z*(SIN_K3 + Z*(SIN_K5 + Z*(SIN_K7 + Z*(SIN_K9
       + Z*(SIN_K11 + Z*SIN_K13))))));
  C := 1.0 + Z*(COS_K2 + Z*(COS_K4 + Z*(COS_K6 + Z*(COS_K8
       + Z*(COS_K10 + Z*(COS_K12 + Z*COS_K14))))));
END;

(* dk.rs ArmSinCos::turned: the sines and cosines after turning G1..G3 by D *)
(* (RAD), by angle addition; FALSE (AUS untouched) when a turn exceeds      *)
(* SMALL_ANGLE_MAX_RAD                                                      *)
FUNCTION SC_GEDREHT (CONST SC :TSC123; CONST D :TPOS_VEKTOR; VAR AUS :TSC123) :BOOLEAN;
VAR D23, SD1, CD1, SD2, CD2, SD23, CD23 :REAL;
BEGIN
  D23 := D.VEC[2] + D.VEC[3];
  IF NOT ((ABS (D.VEC[1]) <= SMALL_ANGLE_MAX_RAD) AND (ABS (D.VEC[2]) <= SMALL_ANGLE_MAX_RAD)
          AND (ABS (D23) <= SMALL_ANGLE_MAX_RAD))
  THEN
    BEGIN
      SC_GEDREHT := FALSE;
      EXIT;
    END;
  SMALL_SINCOS (D.VEC[1], SD1, CD1);
  SMALL_SINCOS (D.VEC[2], SD2, CD2);
  SMALL_SINCOS (D23, SD23, CD23);
  AUS.S1 := SC.S1*CD1 + SC.C1*SD1;
  AUS.C1 := SC.C1*CD1 - SC.S1*SD1;
  AUS.S2 := SC.S2*CD2 + SC.C2*SD2;
  AUS.C2 := SC.C2*CD2 - SC.S2*SD2;
  AUS.S23 := SC.S23*CD23 + SC.C23*SD23;
  AUS.C23 := SC.C23*CD23 - SC.S23*SD23;
  SC_GEDREHT := TRUE;
END;

(* R0_3: columns x3, y3, z3                                                 *)
FUNCTION A03_ORI (CONST SC :TSC123) :TDREH_MATRIX;
VAR R :TDREH_MATRIX;
BEGIN
  WITH SC DO
  BEGIN
    R.MAT[1,1] := S1*S23;   R.MAT[1,2] := C1;   R.MAT[1,3] := -S1*C23;
    R.MAT[2,1] := -C1*S23;  R.MAT[2,2] := S1;   R.MAT[2,3] := C1*C23;
    R.MAT[3,1] := C23;      R.MAT[3,2] := 0.0;  R.MAT[3,3] := S23;
  END;
  A03_ORI := R;
END;

(* Wrist point W (MM): the point of axis 4 at L5 from frame 3               *)
FUNCTION HW_PUNKT (CONSTREF G :TTRAFO_GLOBAL; CONST SC :TSC123) :TPOS_VEKTOR;
VAR RHO :REAL;
BEGIN
  WITH G.ARM, SC DO
  BEGIN
    RHO := L3 - L2*S2 - L4*S23 + L5*C23;
    HW_PUNKT := VEC3 (-S1*RHO, C1*RHO, L1 + L2*C2 + L4*C23 + L5*S23);
  END;
END;

(* R3_6 from the wrist sines and cosines                                    *)
FUNCTION A36_ORI (S4, C4, S5, C5, S6, C6 :REAL) :TDREH_MATRIX;
VAR R :TDREH_MATRIX;
BEGIN
  R.MAT[1,1] := -S4*C5*C6 - C4*S6;
  R.MAT[1,2] := S4*C5*S6 - C4*C6;
  R.MAT[1,3] := S4*S5;
  R.MAT[2,1] := C4*C5*C6 - S4*S6;
  R.MAT[2,2] := -C4*C5*S6 - S4*C6;
  R.MAT[2,3] := -C4*S5;
  R.MAT[3,1] := S5*C6;
  R.MAT[3,2] := -S5*S6;
  R.MAT[3,3] := C5;
  A36_ORI := R;
END;

(* Flange origin minus W, in frame 3 (MM): L6*(x4 - x5) + L7*z5             *)
FUNCTION FLANSCH_HW (CONSTREF G :TTRAFO_GLOBAL; S4, C4, S5, C5 :REAL) :TPOS_VEKTOR;
VAR V :REAL;
BEGIN
  WITH G.ARM DO
  BEGIN
    V := 1.0 - C5;
    FLANSCH_HW := VEC3 (-L6*S4*V + L7*S4*S5,
                        L6*C4*V - L7*C4*S5,
                        -L6*S5 + L7*C5);
  END;
END;

(*--------------------------------------------------------------------------*)
(* INVERSE KINEMATICS, ik.rs: start from the old wrist (level 1 closed     *)
(* form), level 2 closed form for the wrist, Newton on G1..G3 with a        *)
(* forward-difference Jacobian and damped least squares (Cholesky).         *)
(*--------------------------------------------------------------------------*)

(* THAND, TAUSW, TIK, TIK_LOESUNG: see the interface (T35-REF: exported   *)
(* for T35_ALL and T35_NEAR).                                               *)

(* Rotation by (S, C) about the unit axis K (Rodrigues)                     *)
FUNCTION ROT_AXIS (CONST K :TPOS_VEKTOR; S, C :REAL) :TDREH_MATRIX;
VAR V, K1, K2, K3 :REAL;
    R :TDREH_MATRIX;
BEGIN
  V := 1.0 - C;
  K1 := K.VEC[1]; K2 := K.VEC[2]; K3 := K.VEC[3];
  R.MAT[1,1] := C + K1*K1*V;
  R.MAT[1,2] := K1*K2*V - K3*S;
  R.MAT[1,3] := K1*K3*V + K2*S;
  R.MAT[2,1] := K2*K1*V + K3*S;
  R.MAT[2,2] := C + K2*K2*V;
  R.MAT[2,3] := K2*K3*V - K1*S;
  R.MAT[3,1] := K3*K1*V - K2*S;
  R.MAT[3,2] := K3*K2*V + K1*S;
  R.MAT[3,3] := C + K3*K3*V;
  ROT_AXIS := R;
END;

(* The wrist flip nearest the old G4..G6 (ik.rs wrist_sign): of (G4,G5,G6)  *)
(* and (G4+PI,-G5,G6+PI) the first is nearer exactly when                   *)
(* COS(DG4) + COS(DG6) + SIN G5 * SIN G5_ALT >= 0: no trigonometry.         *)
FUNCTION HAND_VZ (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                  CONST M :TDREH_MATRIX; SABS :REAL) :REAL;
VAR S4, C4, S6, C6, SCORE :REAL;
BEGIN
  IF SABS <= G.EPS_WRIST
  THEN
    BEGIN
      IF P.S5_ALT >= 0.0 THEN HAND_VZ := 1.0 ELSE HAND_VZ := -1.0;
    END
  ELSE
    BEGIN
      S4 := M.MAT[1,3] / SABS;
      C4 := -M.MAT[2,3] / SABS;
      S6 := -M.MAT[3,2] / SABS;
      C6 := M.MAT[3,1] / SABS;
      SCORE := S4*P.S4_ALT + C4*P.C4_ALT + S6*P.S6_ALT + C6*P.C6_ALT + SABS*P.S5_ALT;
      IF SCORE >= 0.0 THEN HAND_VZ := 1.0 ELSE HAND_VZ := -1.0;
    END;
END;

(* Level 2 (ik.rs wrist): the wrist for the frame-3 orientation A03; the    *)
(* flip is VZ when MIT_VZ, else the one nearest the old values.             *)
FUNCTION HAND (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
               CONST A03 :TDREH_MATRIX; MIT_VZ :BOOLEAN; VZ :REAL) :THAND;
VAR H :THAND;
    SABS, K :REAL;
BEGIN
  H.M := MAT_TMUL (A03, P.ZIEL.ORI);
  SABS := SQRT (H.M.MAT[1,3]*H.M.MAT[1,3] + H.M.MAT[2,3]*H.M.MAT[2,3]);
  IF MIT_VZ THEN H.VZ := VZ ELSE H.VZ := HAND_VZ (G, P, H.M, SABS);
  H.S5 := H.VZ*SABS;
  H.C5 := H.M.MAT[3,3];
  IF SABS <= G.EPS_WRIST
  THEN
    BEGIN                 (* SINGULAER: G5 = 0, G4 BLEIBT *)
      H.S4 := P.S4_ALT;
      H.C4 := P.C4_ALT;
      H.SINGULAER := TRUE;
    END
  ELSE
    BEGIN
      H.S4 := H.M.MAT[1,3] / H.S5;
      H.C4 := -H.M.MAT[2,3] / H.S5;
      H.SINGULAER := FALSE;
    END;
  (* FOR G5 WITHIN +-90 DEG WRITTEN WITH M13 = S4*S5, M23 = -C4*S5 AND       *)
  (* TAN(G5/2) = S5/(1+C5): INDEPENDENT OF THE CHOICE OF G4, SO CONTINUOUS   *)
  (* INTO THE SINGULAR BAND (ik.rs wrist)                                   *)
  IF H.C5 >= 0.0
  THEN
    BEGIN
      K := G.ARM.L7 - G.ARM.L6*H.S5/(1.0 + H.C5);
      H.U := MAT_VEC (A03, VEC3 (H.M.MAT[1,3]*K, H.M.MAT[2,3]*K,
                                 G.ARM.L7*H.C5 - G.ARM.L6*H.S5));
    END
  ELSE
    H.U := MAT_VEC (A03, FLANSCH_HW (G, H.S4, H.C4, H.S5, H.C5));
  HAND := H;
END;

(* The residual for the arm angles of SC (ik.rs eval); the wrist flip held  *)
(* when P.MIT_VZ (ik/newton.rs Problem.flip)                                *)
FUNCTION AUSWERTUNG (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                     CONST SC :TSC123) :TAUSW;
VAR E :TAUSW;
BEGIN
  E.W := HW_PUNKT (G, SC);
  E.A03 := A03_ORI (SC);
  E.HAND := HAND (G, P, E.A03, P.MIT_VZ, P.VZ);
  E.F := VEC_SUB (VEC_ADD (E.W, E.HAND.U), P.ZIEL.POS);
  AUSWERTUNG := E;
END;

(* The axis of arm joint ACHSE (1..3) at SC: unit direction K and a point O *)
(* on it (ik/newton.rs joint_axis)                                          *)
PROCEDURE GELENK_ACHSE (CONSTREF G :TTRAFO_GLOBAL; CONST SC :TSC123; ACHSE :INTEGER;
                        VAR K, O :TPOS_VEKTOR);
BEGIN
  WITH G.ARM DO
    CASE ACHSE OF
      1 : BEGIN
            K := VEC3 (0.0, 0.0, 1.0);
            O := VEC3 (0.0, 0.0, 0.0);
          END;
      2 : BEGIN
            K := VEC3 (SC.C1, SC.S1, 0.0);
            O := VEC3 (-L3*SC.S1, L3*SC.C1, L1);
          END;
      ELSE
          BEGIN
            K := VEC3 (SC.C1, SC.S1, 0.0);
            O := VEC3 (-L3*SC.S1 + L2*SC.S1*SC.S2,
                       L3*SC.C1 - L2*SC.C1*SC.S2,
                       L1 + L2*SC.C2);
          END;
    END;
END;

(* The residual after turning joint ACHSE (1..3) by FD_STEP_RAD from E      *)
(* (ik.rs eval_turned): exact rotations, no trigonometry.                   *)
FUNCTION AUSW_GEDREHT (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                       CONST E :TAUSW; CONST SC :TSC123; ACHSE :INTEGER) :TPOS_VEKTOR;
VAR K, O, W :TPOS_VEKTOR;
    ROT :TDREH_MATRIX;
    H :THAND;
BEGIN
  GELENK_ACHSE (G, SC, ACHSE, K, O);
  ROT := ROT_AXIS (K, FD_SIN, FD_COS);
  W := VEC_ADD (O, MAT_VEC (ROT, VEC_SUB (E.W, O)));
  H := HAND (G, P, MAT_MUL (ROT, E.A03), TRUE, E.HAND.VZ);
  AUSW_GEDREHT := VEC_SUB (VEC_ADD (W, H.U), P.ZIEL.POS);
END;

(* J*X = B as (J'J + LAMBDA^2*I)*X = J'B by Cholesky, LAMBDA =              *)
(* DLS_LAMBDA_REL * largest column norm (ik.rs solve_dls).                  *)
FUNCTION SOLVE_DLS (CONST J :TDREH_MATRIX; CONST B :TPOS_VEKTOR) :TPOS_VEKTOR;
VAR A :TDREH_MATRIX;
    JB1, JB2, JB3, LAM2,
    L00, L10, L20, L11, L21, L22, Y0, Y1, Y2, X0, X1, X2 :REAL;
    I :INTEGER;
BEGIN
  A := MAT_TMUL (J, J);
  JB1 := J.MAT[1,1]*B.VEC[1] + J.MAT[2,1]*B.VEC[2] + J.MAT[3,1]*B.VEC[3];
  JB2 := J.MAT[1,2]*B.VEC[1] + J.MAT[2,2]*B.VEC[2] + J.MAT[3,2]*B.VEC[3];
  JB3 := J.MAT[1,3]*B.VEC[1] + J.MAT[2,3]*B.VEC[2] + J.MAT[3,3]*B.VEC[3];
  LAM2 := DLS_LAMBDA_REL*DLS_LAMBDA_REL
          * FMAX_R (FMAX_R (A.MAT[1,1], A.MAT[2,2]), A.MAT[3,3]);
  FOR I := 1 TO 3 DO
    A.MAT[I,I] := A.MAT[I,I] + LAM2;
  (* CHOLESKY A = L*L' *)
  L00 := SQRT (A.MAT[1,1]);
  L10 := A.MAT[2,1] / L00;
  L20 := A.MAT[3,1] / L00;
  L11 := SQRT (A.MAT[2,2] - L10*L10);
  L21 := (A.MAT[3,2] - L20*L10) / L11;
  L22 := SQRT (A.MAT[3,3] - L20*L20 - L21*L21);
  Y0 := JB1 / L00;
  Y1 := (JB2 - L10*Y0) / L11;
  Y2 := (JB3 - L20*Y0 - L21*Y1) / L22;
  X2 := Y2 / L22;
  X1 := (Y1 - L21*X2) / L11;
  X0 := (Y0 - L10*X1 - L20*X2) / L00;
  SOLVE_DLS := VEC3 (X0, X1, X2);
END;

FUNCTION KREUZ (CONST A, B :TPOS_VEKTOR) :TPOS_VEKTOR;
BEGIN
  KREUZ := VEC3 (A.VEC[2]*B.VEC[3] - A.VEC[3]*B.VEC[2],
                 A.VEC[3]*B.VEC[1] - A.VEC[1]*B.VEC[3],
                 A.VEC[1]*B.VEC[2] - A.VEC[2]*B.VEC[1]);
END;

(* ik/newton.rs jacobian_analytic: the Jacobian of the residual in G1..G3   *)
(* (MM/RAD) at E. With the wrist re-solved for the fixed target orientation *)
(* the flange sits at U = -L6*TAU*(Z3 + Z6) + L7*Z6 from W (TAU =          *)
(* TAN(G5/2)), so turning arm joint I about its axis K through O moves it  *)
(* by K x (W - O) - L6*(DTAU*(Z3 + Z6) + TAU*K x Z3), DTAU =               *)
(* -(1 + TAU^2)/(2*SIN G5)*(K x Z3).Z6. FALSE in the singular band, where  *)
(* G4 is held and the difference Jacobian is used.                         *)
FUNCTION JACOBI_ANALYTISCH (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                            CONST E :TAUSW; CONST SC :TSC123;
                            VAR J :TDREH_MATRIX) :BOOLEAN;
VAR Z3, Z6, ZS, K, O, KZ, KW :TPOS_VEKTOR;
    TAU, GF, DTAU :REAL;
    C, R :INTEGER;
BEGIN
  IF E.HAND.SINGULAER THEN
    BEGIN
      JACOBI_ANALYTISCH := FALSE;
      EXIT;
    END;
  Z3 := VEC3 (E.A03.MAT[1,3], E.A03.MAT[2,3], E.A03.MAT[3,3]);
  Z6 := VEC3 (P.ZIEL.ORI.MAT[1,3], P.ZIEL.ORI.MAT[2,3], P.ZIEL.ORI.MAT[3,3]);
  IF E.HAND.C5 >= 0.0
  THEN TAU := E.HAND.S5 / (1.0 + E.HAND.C5)
  ELSE TAU := (1.0 - E.HAND.C5) / E.HAND.S5;
  GF := (1.0 + TAU*TAU) / (2.0*E.HAND.S5);
  ZS := VEC_ADD (Z3, Z6);
  FOR C := 1 TO 3 DO
  BEGIN
    GELENK_ACHSE (G, SC, C, K, O);
    KZ := KREUZ (K, Z3);
    DTAU := -GF*(KZ.VEC[1]*Z6.VEC[1] + KZ.VEC[2]*Z6.VEC[2] + KZ.VEC[3]*Z6.VEC[3]);
    KW := KREUZ (K, VEC_SUB (E.W, O));
    FOR R := 1 TO 3 DO
      J.MAT[R,C] := KW.VEC[R] - G.ARM.L6*(DTAU*ZS.VEC[R] + TAU*KZ.VEC[R]);
  END;
  JACOBI_ANALYTISCH := TRUE;
END;

(* ik/newton.rs jacobian_fd: the forward-difference Jacobian at E (MM/RAD) *)
FUNCTION JACOBI_DIFF (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                      CONST E :TAUSW; CONST SC :TSC123) :TDREH_MATRIX;
VAR FC :TPOS_VEKTOR;
    J :TDREH_MATRIX;
    R, C :INTEGER;
BEGIN
  FOR C := 1 TO 3 DO
  BEGIN
    FC := AUSW_GEDREHT (G, P, E, SC, C);
    FOR R := 1 TO 3 DO
      J.MAT[R,C] := (FC.VEC[R] - E.F.VEC[R]) / FD_STEP_RAD;
  END;
  JACOBI_DIFF := J;
END;

(* ik/newton.rs jacobian: the Jacobian at E, analytic or by differences in *)
(* the singular band, and which                                             *)
FUNCTION JACOBI (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK; CONST E :TAUSW;
                 CONST SC :TSC123; VAR ANALYTISCH :BOOLEAN) :TDREH_MATRIX;
VAR J :TDREH_MATRIX;
BEGIN
  ANALYTISCH := JACOBI_ANALYTISCH (G, P, E, SC, J);
  IF NOT ANALYTISCH THEN J := JACOBI_DIFF (G, P, E, SC);
  JACOBI := J;
END;

(* ik/newton.rs jacobian_at: the Jacobian at the arm angles Q as Newton     *)
(* forms it, and whether it is the analytic one                             *)
FUNCTION JACOBI_BEI (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                     CONST Q :TPOS_VEKTOR; VAR ANALYTISCH :BOOLEAN) :TDREH_MATRIX;
VAR SC :TSC123;
    E :TAUSW;
BEGIN
  SC := SC123 (Q.VEC[1], Q.VEC[2], Q.VEC[3]);
  E := AUSWERTUNG (G, P, SC);
  JACOBI_BEI := JACOBI (G, P, E, SC, ANALYTISCH);
END;

(* The Newton step for G1..G3 at E (ik.rs step), its Jacobian JAC (analytic,*)
(* or by differences in the singular band) and which one                    *)
FUNCTION NEWTON_SCHRITT (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                         CONST E :TAUSW; CONST SC :TSC123;
                         VAR JAC :TDREH_MATRIX; VAR ANALYTISCH :BOOLEAN) :TPOS_VEKTOR;
VAR D :TPOS_VEKTOR;
    BIG, S :REAL;
BEGIN
  JAC := JACOBI (G, P, E, SC, ANALYTISCH);
  D := SOLVE_DLS (JAC, VEC3 (-E.F.VEC[1], -E.F.VEC[2], -E.F.VEC[3]));
  BIG := FMAX_R (FMAX_R (ABS (D.VEC[1]), ABS (D.VEC[2])), ABS (D.VEC[3]));
  IF BIG > MAX_STEP_RAD
  THEN
    BEGIN
      S := MAX_STEP_RAD / BIG;
      D := VEC3 (D.VEC[1]*S, D.VEC[2]*S, D.VEC[3]*S);
    END;
  NEWTON_SCHRITT := D;
END;

(* G1..G6 (RAD) of a converged evaluation with arm angles Q (ik.rs angles); *)
(* G6 is solved for the G4 and G5 returned.                                 *)
FUNCTION WINKEL (CONSTREF P :TIK; CONST Q :TPOS_VEKTOR; CONST H :THAND) :TGELENK;
VAR G :TGELENK;
    C6, S6 :REAL;
BEGIN
  G[1] := Q.VEC[1]; G[2] := Q.VEC[2]; G[3] := Q.VEC[3];
  IF H.SINGULAER
  THEN G[4] := P.ALT[4]         (* G5 = 0: G4 BLEIBT *)
  ELSE G[4] := ATAN2_R (H.S4, H.C4);
  G[5] := ATAN2_R (H.S5, H.C5);
  (* G6 FOR THE G4, G5 RETURNED: RZ(G6) = R3_5' * M, FIRST COLUMN *)
  C6 := -H.S4*H.C5*H.M.MAT[1,1] + H.C4*H.C5*H.M.MAT[2,1] + H.S5*H.M.MAT[3,1];
  S6 := -H.C4*H.M.MAT[1,1] - H.S4*H.M.MAT[2,1];
  G[6] := ATAN2_R (S6, C6);
  WINKEL := G;
END;

(* Where a failure lies (ik.rs classify_failure): beyond reach (2), inside  *)
(* the inner limit (3) or neither (6), on the wrist point the last wrist    *)
(* needs.                                                                   *)
FUNCTION FEHLER_ART (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK;
                     CONST E :TAUSW; CONST SC :TSC123) :INTEGER;
VAR NEED :TPOS_VEKTOR;
    RHO, R, H, K :REAL;
BEGIN
  WITH G, ARM DO
  BEGIN
    NEED := VEC_SUB (P.ZIEL.POS, E.HAND.U);
    RHO := -NEED.VEC[1]*SC.S1 + NEED.VEC[2]*SC.C1;
    R := RHO - L3;
    H := NEED.VEC[3] - L1;
    K := (R*R + H*H - L2*L2 - L56*L56) / (2.0*L2*L56);
    IF K > 1.0 + EPS_AUSGESTRECKT
    THEN FEHLER_ART := TE_AUSSER_REICHW
    ELSE IF K < -1.0 - EPS_EINGEKLAFFT
      THEN FEHLER_ART := TE_INNERE_GRENZE
      ELSE FEHLER_ART := TE_KEINE_KONV;
  END;
END;

(* Level 1 (ik.rs arm_from_wrist): G1..G3 for the wrist point W in closed    *)
(* form, shoulder and elbow branches nearest the old G1, G3. FALSE when W    *)
(* lies within EPS_AXIS2 of axis 2.                                         *)
FUNCTION ARM_AUS_HW (CONSTREF G :TTRAFO_GLOBAL; CONST W :TPOS_VEKTOR;
                     CONST ALT :TGELENK; VAR Q :TPOS_VEKTOR; VAR SC :TSC123) :BOOLEAN;
VAR RXY, T1, S1, C1, RHO, FRONT, R, H, DQ, D, K, WURZ, TA, TB, T2, T3, CK,
    QX, QY, DEN, C2, S2, SG, CG, C3, S3 :REAL;
BEGIN
  WITH G, ARM DO
  BEGIN
    RXY := SQRT (W.VEC[1]*W.VEC[1] + W.VEC[2]*W.VEC[2]);
    IF RXY <= EPS_AXIS1
    THEN
      BEGIN               (* W AUF ACHSE 1: G1 BLEIBT *)
        T1 := ALT[1];
        S1 := SIN_R (T1);
        C1 := COS_R (T1);
        RHO := -W.VEC[1]*S1 + W.VEC[2]*C1;
      END
    ELSE
      BEGIN
        FRONT := ATAN2_R (-W.VEC[1], W.VEC[2]);
        IF ANG_DIST (FRONT, ALT[1]) <= PI_HALBE_D
        THEN
          BEGIN
            T1 := FRONT;
            S1 := -W.VEC[1] / RXY;
            C1 := W.VEC[2] / RXY;
            RHO := RXY;
          END
        ELSE
          BEGIN
            T1 := ATAN2_R (W.VEC[1], -W.VEC[2]);
            S1 := W.VEC[1] / RXY;
            C1 := -W.VEC[2] / RXY;
            RHO := -RXY;
          END;
      END;
    R := RHO - L3;
    H := W.VEC[3] - L1;
    DQ := R*R + H*H;
    D := SQRT (DQ);
    IF D <= EPS_AXIS2
    THEN
      BEGIN
        ARM_AUS_HW := FALSE;
        EXIT;
      END;
    (* SIN(G3+GAMMA), CLAMPED TO THE REACH LIMITS *)
    K := (DQ - L2*L2 - L56*L56) / (2.0*L2*L56);
    IF K < -1.0 THEN K := -1.0;
    IF K > 1.0 THEN K := 1.0;
    WURZ := SQRT (1.0 - K*K);
    TA := ATAN2_R (K, WURZ);
    TA := TA - GAMMA;
    TB := ATAN2_R (K, -WURZ);
    TB := TB - GAMMA;
    IF ANG_DIST (TA, ALT[3]) <= ANG_DIST (TB, ALT[3])
    THEN
      BEGIN
        T3 := TA;
        CK := WURZ;
      END
    ELSE
      BEGIN
        T3 := TB;
        CK := -WURZ;
      END;
    (* ROT(G2)*Q = (R, H)*|Q|/D, Q = (L56*COS(G3+GAMMA), L2 + L56*SIN(G3+GAMMA)) *)
    QX := L56*CK;
    QY := L2 + L56*K;
    DEN := SQRT (QX*QX + QY*QY) * D;
    C2 := (QX*R + QY*H) / DEN;
    S2 := (QX*H - QY*R) / DEN;
    T2 := ATAN2_R (S2, C2);
    SG := L4 / L56;
    CG := L5 / L56;
    C3 := CK*CG + K*SG;
    S3 := K*CG - CK*SG;
    SC.S1 := S1;
    SC.C1 := C1;
    SC.S2 := S2;
    SC.C2 := C2;
    SC.S23 := S2*C3 + C2*S3;
    SC.C23 := C2*C3 - S2*S3;
    Q := VEC3 (T1, T2, T3);
    ARM_AUS_HW := TRUE;
  END;
END;

(* ik.rs Problem::newton: Newton on G1..G3 from Q (sines/cosines SC,       *)
(* residual E), at most MAX_IT evaluations of the residual, E included.     *)
(* Returns 0 with L (angles, iterations, error and the Jacobian of the last *)
(* step), or the TRANS_ERR code 2, 3, 4 or 6.                               *)
FUNCTION NEWTON (CONSTREF G :TTRAFO_GLOBAL; CONSTREF P :TIK; Q :TPOS_VEKTOR;
                 SC :TSC123; E :TAUSW; MAX_IT :INTEGER; VAR L :TIK_LOESUNG) :INTEGER;
VAR ERR, JAC_DIST, JAC_VZ :REAL;
    D, O1 :TPOS_VEKTOR;
    JAC, J :TDREH_MATRIX;
    SC_NEU :TSC123;
    IT, R, C :INTEGER;
    JAC_ANA, ANA :BOOLEAN;
BEGIN
  FOR R := 1 TO 3 DO
    FOR C := 1 TO 3 DO
      JAC.MAT[R,C] := 0.0;
  JAC_DIST := INFINITY;
  JAC_VZ := 0.0;
  JAC_ANA := FALSE;
  WITH G, ARM DO
  BEGIN
    FOR IT := 1 TO MAX_IT DO
    BEGIN
      ERR := VEC_NORM (E.F);
      IF ERR <= TOL_POS
      THEN
        BEGIN
          O1 := VEC3 (-L3*SC.S1, L3*SC.C1, L1);
          IF VEC_NORM (VEC_SUB (E.W, O1)) <= EPS_AXIS2
          THEN
            BEGIN         (* HW-PKT LIEGT IN GELENK 2 *)
              NEWTON := TE_GELENK_2;
              EXIT;
            END;
          L.GEL := WINKEL (P, Q, E.HAND);
          L.ITER := IT;
          L.FEHLER := ERR;
          L.JAC := JAC;
          L.JAC_DIST := JAC_DIST;
          L.JAC_VZ := JAC_VZ;
          L.JAC_ANALYTISCH := JAC_ANA;
          L.S5 := E.HAND.S5;
          L.C5 := E.HAND.C5;
          L.RHO := ABS (-E.W.VEC[1]*SC.S1 + E.W.VEC[2]*SC.C1);
          NEWTON := TE_OK;
          EXIT;
        END;
      IF (NOT FINITE_R (ERR)) OR (IT = MAX_IT) THEN BREAK;
      D := NEWTON_SCHRITT (G, P, E, SC, J, ANA);
      JAC := J;
      JAC_DIST := VEC_NORM (D);
      JAC_VZ := E.HAND.VZ;
      JAC_ANA := ANA;
      Q := VEC3 (Q.VEC[1] + D.VEC[1], Q.VEC[2] + D.VEC[2], Q.VEC[3] + D.VEC[3]);
      (* STEPS ARE AT MOST MAX_STEP_RAD PER ANGLE: THE SINES AND COSINES     *)
      (* FOLLOW BY ANGLE ADDITION, WITHOUT SIN AND COS                       *)
      IF SC_GEDREHT (SC, D, SC_NEU)
      THEN SC := SC_NEU
      ELSE SC := SC123 (Q.VEC[1], Q.VEC[2], Q.VEC[3]);
      E := AUSWERTUNG (G, P, SC);
    END;
    NEWTON := FEHLER_ART (G, P, E, SC);
  END;
END;

(* ik/newton.rs Problem::new: reaching ZIEL from the old G1..G6 ALT, the     *)
(* wrist flip held at VZ when MIT_VZ, else chosen nearest the old values    *)
FUNCTION IK_PROBLEM (CONST ZIEL :THOMO_TRAMA; CONST ALT :TGELENK;
                     MIT_VZ :BOOLEAN; VZ :REAL) :TIK;
VAR P :TIK;
BEGIN
  P.ZIEL := ZIEL;
  P.ALT := ALT;
  P.MIT_VZ := MIT_VZ;
  P.VZ := VZ;
  P.S4_ALT := SIN_R (ALT[4]); P.C4_ALT := COS_R (ALT[4]);
  P.S5_ALT := SIN_R (ALT[5]);
  P.S6_ALT := SIN_R (ALT[6]); P.C6_ALT := COS_R (ALT[6]);
  IK_PROBLEM := P;
END;

(* ik/newton.rs beyond_reach, the quick reject: every wrist point lies       *)
(* within L7 + 2*L6 of the flange; if even the nearest shoulder position    *)
(* cannot reach that ball, nothing can                                      *)
FUNCTION AUSSER_REICHWEITE (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA) :BOOLEAN;
VAR PXY, DZ, DMIN :REAL;
BEGIN
  WITH G, ARM DO
  BEGIN
    PXY := SQRT (ZIEL.POS.VEC[1]*ZIEL.POS.VEC[1] + ZIEL.POS.VEC[2]*ZIEL.POS.VEC[2]);
    DZ := ZIEL.POS.VEC[3] - L1;
    DMIN := SQRT ((PXY - L3)*(PXY - L3) + DZ*DZ);
    AUSSER_REICHWEITE := DMIN - R_WRIST > (L2 + L56) * (1.0 + EPS_AUSGESTRECKT);
  END;
END;

(* ik/newton.rs far_turn: the old flange orientation R0_3(OLD)*R36_ALT more *)
(* than 90 deg from the target R, given M = R0_3(OLD)'*R: the trace of      *)
(* R36_ALT'*M (1 + 2*COS OF THE ANGLE) below FAR_TURN_TRACE; FALSE FOR NAN  *)
FUNCTION WEIT_GEDREHT (CONST R36_ALT, M :TDREH_MATRIX) :BOOLEAN;
VAR TR :REAL;
    I, J :INTEGER;
BEGIN
  TR := 0.0;
  FOR I := 1 TO 3 DO
    FOR J := 1 TO 3 DO
      TR := TR + R36_ALT.MAT[I,J]*M.MAT[I,J];
  WEIT_GEDREHT := TR < FAR_TURN_TRACE;
END;

(* ik.rs solve: the IK for the flange frame ZIEL (robot-foot frame) from    *)
(* the old G1..G6. Returns 0 with L, or the TRANS_ERR code 2, 3, 4 or 6.    *)
FUNCTION IK_LOESEN (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                    CONST ALT :TGELENK; VAR L :TIK_LOESUNG) :INTEGER;
BEGIN
  IK_LOESEN := IK_LOESEN_BEGRENZT (G, ZIEL, ALT, FALSE, L);
END;

(* ik/newton.rs solve_turn_limited: IK_LOESEN, but with WEIT_AUSLASSEN it   *)
(* gives up at once (code 6, no iteration) when WEIT_GEDREHT holds for the  *)
(* old values (RTRAN then computes every solution anyway)                   *)
FUNCTION IK_LOESEN_BEGRENZT (CONSTREF G :TTRAFO_GLOBAL; CONST ZIEL :THOMO_TRAMA;
                             CONST ALT :TGELENK; WEIT_AUSLASSEN :BOOLEAN;
                             VAR L :TIK_LOESUNG) :INTEGER;
VAR P :TIK;
    S4O, C4O, S5O, C5O, S6O, C6O :REAL;
    V6, V0, W0, Q_ALT, Q0 :TPOS_VEKTOR;
    SC_ALT, SC0 :TSC123;
    E_ALT :TAUSW;
    R36_ALT :TDREH_MATRIX;
    NAH :BOOLEAN;
    RC, USED :INTEGER;
BEGIN
  WITH G, ARM DO
  BEGIN
    (* SCHNELLTEST *)
    IF AUSSER_REICHWEITE (G, ZIEL)
    THEN
      BEGIN
        IK_LOESEN_BEGRENZT := TE_AUSSER_REICHW;
        EXIT;
      END;
    P := IK_PROBLEM (ZIEL, ALT, FALSE, 0.0);
    S4O := P.S4_ALT; C4O := P.C4_ALT;
    S5O := SIN_R (ALT[5]); C5O := COS_R (ALT[5]);
    S6O := P.S6_ALT; C6O := P.C6_ALT;
    R36_ALT := A36_ORI (S4O, C4O, S5O, C5O, S6O, C6O);

    (* START FROM THE OLD ARM ANGLES WHEN THEY ARE NEAR THE TARGET; ELSE,   *)
    (* OR WHEN THAT DOES NOT CONVERGE, THE REPORT'S STEP 1: W FROM THE OLD  *)
    (* WRIST, THEN THE ARM IN CLOSED FORM WITH THE BRANCHES NEAREST THE OLD *)
    (* VALUES                                                               *)
    Q_ALT := VEC3 (ALT[1], ALT[2], ALT[3]);
    SC_ALT := SC123 (ALT[1], ALT[2], ALT[3]);
    E_ALT := AUSWERTUNG (G, P, SC_ALT);
    IF WEIT_AUSLASSEN AND WEIT_GEDREHT (R36_ALT, E_ALT.HAND.M)
    THEN
      BEGIN
        IK_LOESEN_BEGRENZT := TE_KEINE_KONV;
        EXIT;
      END;
    NAH := VEC_NORM (E_ALT.F) <= START_OLD_MAX_MM;   (* FALSE FOR NAN TOO *)
    USED := 0;
    IF NAH
    THEN
      BEGIN
        RC := NEWTON (G, P, Q_ALT, SC_ALT, E_ALT, MAX_ITER, L);
        IF RC <> TE_KEINE_KONV
        THEN
          BEGIN
            IK_LOESEN_BEGRENZT := RC;
            EXIT;
          END;
        USED := MAX_ITER;
      END;
    V6 := MAT_TVEC (R36_ALT, FLANSCH_HW (G, S4O, C4O, S5O, C5O));
    V0 := MAT_VEC (ZIEL.ORI, V6);
    W0 := VEC_SUB (ZIEL.POS, V0);
    IF ARM_AUS_HW (G, W0, ALT, Q0, SC0)
    THEN RC := NEWTON (G, P, Q0, SC0, AUSWERTUNG (G, P, SC0), MAX_ITER, L)
    ELSE IF NOT NAH
    THEN RC := NEWTON (G, P, Q_ALT, SC_ALT, E_ALT, MAX_ITER, L)
    ELSE RC := TE_KEINE_KONV;
    IF RC = TE_OK THEN L.ITER := L.ITER + USED;
    IK_LOESEN_BEGRENZT := RC;
  END;
END;

(*==========================================================================*)
(* T35-REF: the seed's skeletons with their bodies. Adaptations (README.md, *)
(* "Deviations from the seed text"):                                        *)
(*   "EXPORT PROCEDURE" -> CDECL + PUBLIC NAME;                             *)
(*   "VAR I :FAST INTEGER" -> "VAR I :INTEGER";                             *)
(*   "WITH TRAF0_GLOBAL[KIN]" -> "WITH TRAFO_GLOBAL[KIN]", after a KIN      *)
(*   check (range checks are on: KIN outside 1..MAX_KIN must not index);    *)
(*   "TRF_CNT := TRF_CNT+1" -> explicit wrap 32767 -> -32768 (-Co is on);   *)
(*   GRAD_RAD_FAKTOR/GRAD_180/GRAD_360 -> the full-precision DEG_TO_RAD,    *)
(*   PI_D, TAU_D, and the WHILE loops -> UNWRAP_NEAR (same result);         *)
(*   TRANS_ERR := 0 on success, and at 99 the slot's TRANS_ERR is copied    *)
(*   to the global one (inside WITH, TRANS_ERR is the slot's field).        *)
(*==========================================================================*)

(*T35-REF: project: the input domain of every entry point (domain.rs       *)
(* check_vtran, check_rtran, check_tran), after the finiteness checks.     *)
FUNCTION IM_BEREICH (X, MAX :REAL) :BOOLEAN;
BEGIN
  IM_BEREICH := ABS (X) <= MAX;
END;

(* MK1..6 and their coupled joint values (degrees) within ANGLE_MAX_DEG     *)
FUNCTION ACHSEN_IM_BEREICH (CONSTREF G :TTRAFO_GLOBAL; CONST MK :REALFELD) :BOOLEAN;
VAR I :INTEGER;
BEGIN
  ACHSEN_IM_BEREICH := FALSE;
  FOR I := 1 TO 6 DO
    IF NOT IM_BEREICH (MK[I], ANGLE_MAX_DEG) THEN EXIT;
  WITH G.KOPPL DO
    ACHSEN_IM_BEREICH := IM_BEREICH (MK[3] + F4*MK[2], ANGLE_MAX_DEG)
      AND IM_BEREICH (MK[5] + F1*MK[4], ANGLE_MAX_DEG)
      AND IM_BEREICH (MK[6] + F2*MK[4] + F3*MK[5], ANGLE_MAX_DEG);
END;

FUNCTION DOMAENE_VTRAN (CONSTREF G :TTRAFO_GLOBAL; CONST MK, RK :REALFELD) :BOOLEAN;
BEGIN
  DOMAENE_VTRAN := ACHSEN_IM_BEREICH (G, MK) AND IM_BEREICH (RK[4], ANGLE_MAX_DEG)
    AND IM_BEREICH (RK[5], ANGLE_MAX_DEG) AND IM_BEREICH (RK[6], ANGLE_MAX_DEG);
END;

FUNCTION DOMAENE_RTRAN (CONSTREF G :TTRAFO_GLOBAL; CONST RK, MK :REALFELD) :BOOLEAN;
BEGIN
  DOMAENE_RTRAN := IM_BEREICH (RK[1], POS_MAX_MM) AND IM_BEREICH (RK[2], POS_MAX_MM)
    AND IM_BEREICH (RK[3], POS_MAX_MM) AND IM_BEREICH (RK[4], ANGLE_MAX_DEG)
    AND IM_BEREICH (RK[5], ANGLE_MAX_DEG) AND IM_BEREICH (RK[6], ANGLE_MAX_DEG)
    AND ACHSEN_IM_BEREICH (G, MK);
END;

FUNCTION DOMAENE_TRAN (CONSTREF T :TTRAN) :BOOLEAN;
VAR I :INTEGER;
BEGIN
  DOMAENE_TRAN := FALSE;
  FOR I := 1 TO 7 DO
    IF NOT IM_BEREICH (T.ACHS_LANG.VEC[I], POS_MAX_MM) THEN EXIT;
  FOR I := 1 TO 4 DO
    IF NOT IM_BEREICH (T.KOPPL_FAKTOR.VEC[I], KOPPL_MAX) THEN EXIT;
  FOR I := 1 TO 3 DO
    IF NOT (IM_BEREICH (T.RK_OFFSET[I], POS_MAX_MM)
            AND IM_BEREICH (T.FLANSCH_KORR[I], POS_MAX_MM)) THEN EXIT;
  FOR I := 4 TO 6 DO
    IF NOT (IM_BEREICH (T.RK_OFFSET[I], ANGLE_MAX_DEG)
            AND IM_BEREICH (T.FLANSCH_KORR[I], ANGLE_MAX_DEG)) THEN EXIT;
  DOMAENE_TRAN := TRUE;
END;

(* The number of axes of the slot, AXANZ clamped to 6..MAX_ACHS (trafo.rs)  *)
FUNCTION ACHSANZAHL (CONSTREF G :TTRAFO_GLOBAL) :INTEGER;
VAR N :INTEGER;
BEGIN
  N := G.AXANZ;
  IF N < AXANZ_MIN THEN N := AXANZ_MIN;
  IF N > MAX_ACHS THEN N := MAX_ACHS;
  ACHSANZAHL := N;
END;

(*+++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++*)
PROCEDURE VTRANP35 (VAR MK,RK :REALFELD; KIN :BYTE); CDECL; PUBLIC NAME 'VTRANP35';
(*+++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++*)

LABEL 99;

VAR I :INTEGER;                 (*T35-REF: seed "FAST INTEGER"*)
    N :INTEGER;                 (*AXANZ*)

    PM,                         (*PM_1 ALS REAL*)
    MK1, MK2, MK3, MK4, MK5, MK6, (*MESS-SYSTEM-WERTE IN RAD*)
    O, A, T,                    (*RAUM-ORIENTIERUNGEN*)
    O_ALT, A_ALT, T_ALT,        (*ALTE ORIENTIERUNGSWINKEL*)
    G1,G2,G3,G4,G5,G6,          (*GELENK-KOORDINATEN*)
    G23,                        (*G2+G3*)

    SIN_G1, SIN_G2, SIN_G3, SIN_G4, SIN_G5, SIN_G6, (*BERECHNETE SINUS-/*)
    COS_G1, COS_G2, COS_G3, COS_G4, COS_G5, COS_G6  (*COSINUS-WERTE,   *)
                                (*SIN_G3/COS_G3 VON G2+G3 (SEED (16)-(27))*)
                       :REAL;
    SC :TSC123;
    SINGULAER :BOOLEAN;

    A03, A36 :TDREH_MATRIX;     (*ORIENTIERUNG VON RAHMEN 3, R3_6*)
    A03_W,                      (*HANDWURZELPUNKT W*)
    A36_P,                      (*FLANSCH - W IN RAHMEN 3*)
    A03_P :TPOS_VEKTOR;         (*FLANSCH - W IM FUSS-SYSTEM*)

    A06,                        (*FLANSCH IM ROBOTERFUSS-SYSTEM*)
    A0F, A0E :THOMO_TRAMA;      (*RKSYS*A06, TCP IM RKS*)

BEGIN
  (*T35-REF: TRF_CNT := TRF_CNT+1 WITH THE WRAP OF THE UNCHECKED INTEGER *)
  IF TRF_CNT = 32767
  THEN TRF_CNT := -32768
  ELSE TRF_CNT := TRF_CNT+1;

  (*T35-REF: KIN CHECK BEFORE THE SLOT IS INDEXED *)
  IF (KIN < 1) OR (KIN > MAX_KIN)
  THEN
    BEGIN
      TRANS_ERR := TE_KIN;
      EXIT;
    END;

{1.1} WITH TRAFO_GLOBAL[KIN] ,ARM DO
  BEGIN
    IF RTYP <> RTYP_T35
    THEN
      BEGIN
        TRANS_ERR := TE_NICHT_INIT;
        GOTO 99;
      END;
    N := ACHSANZAHL (TRAFO_GLOBAL[KIN]);
    FOR I := 1 TO N DO
      IF NOT FINITE_R (MK[I]) THEN
        BEGIN
          TRANS_ERR := TE_NICHT_ENDLICH;
          GOTO 99;
        END;
    FOR I := 4 TO 6 DO
      IF NOT FINITE_R (RK[I]) THEN
        BEGIN
          TRANS_ERR := TE_NICHT_ENDLICH;
          GOTO 99;
        END;
    IF NOT DOMAENE_VTRAN (TRAFO_GLOBAL[KIN], MK, RK) THEN
      BEGIN
        TRANS_ERR := TE_DOMAENE;
        GOTO 99;
      END;

    MK1 := MK[1] * DEG_TO_RAD;
    MK2 := MK[2] * DEG_TO_RAD;
    MK3 := MK[3] * DEG_TO_RAD;
    MK4 := MK[4] * DEG_TO_RAD;
    MK5 := MK[5] * DEG_TO_RAD;
    MK6 := MK[6] * DEG_TO_RAD;

    (*T35-REF: NULLPUNKTE: MK+Z STATT MK VOR DER KOPPLUNG (trafo.rs couple) *)
    MK1 := MK1 + ZERO_OFS[1];
    MK2 := MK2 + ZERO_OFS[2];
    MK3 := MK3 + ZERO_OFS[3];
    MK4 := MK4 + ZERO_OFS[4];
    MK5 := MK5 + ZERO_OFS[5];
    MK6 := MK6 + ZERO_OFS[6];

    (* GELENKWINKEL UND ENTKOPPLUNG DER ACHSEN *)
    PM := PM_1;
    G1 := PM * MK1;
    G2 := PM * MK2;
    G3 := PM * (MK3 + KOPPL.F4*MK2);
    G4 := PM * MK4;
    G5 := PM * (MK5 + KOPPL.F1*MK4);
    G6 := PM * (MK6 + KOPPL.F2*MK4 + KOPPL.F3*MK5);

    (* SINUS UND COSINUS BERECHNEN *)
    G23 := G2 + G3;
    SIN_G1 := SIN_R (G1);
    SIN_G2 := SIN_R (G2);
    SIN_G3 := SIN_R (G23);
    SIN_G4 := SIN_R (G4);
    SIN_G5 := SIN_R (G5);
    SIN_G6 := SIN_R (G6);
    COS_G1 := COS_R (G1);
    COS_G2 := COS_R (G2);
    COS_G3 := COS_R (G23);
    COS_G4 := COS_R (G4);
    COS_G5 := COS_R (G5);
    COS_G6 := COS_R (G6);
    SC.S1 := SIN_G1; SC.C1 := COS_G1;
    SC.S2 := SIN_G2; SC.C2 := COS_G2;
    SC.S23 := SIN_G3; SC.C23 := COS_G3;

    (* DIREKTE KINEMATIK: A06 = A1*...*A6 (dk.rs dk) *)
    A03 := A03_ORI (SC);
    A03_W := HW_PUNKT (TRAFO_GLOBAL[KIN], SC);
    A36_P := FLANSCH_HW (TRAFO_GLOBAL[KIN], SIN_G4, COS_G4, SIN_G5, COS_G5);
    A03_P := MAT_VEC (A03, A36_P);
    A36 := A36_ORI (SIN_G4, COS_G4, SIN_G5, COS_G5, SIN_G6, COS_G6);
    A06.ORI := MAT_MUL (A03, A36);
    A06.POS := VEC_ADD (A03_W, A03_P);

    (* TCP IM RKS: RKSYS * A06 * G_MATRIX *)
    A0F := FRAME_MUL (RKSYS, A06);
    A0E := FRAME_MUL (A0F, G_MATRIX);

    O_ALT := RK[4] * DEG_TO_RAD;
    A_ALT := RK[5] * DEG_TO_RAD;
    T_ALT := RK[6] * DEG_TO_RAD;

    (* O,A,T MIT CA_QUAD-TEST, ZWEIG NAHE A_ALT, SINGULAER BEI CA=0, *)
    (* IN DEN BEREICH VON O_ALT,A_ALT,T_ALT GEBRACHT                *)
    IF NOT OAT_FROM_ROT (A0E.ORI, O_ALT, A_ALT, T_ALT, EPS_CA, O, A, T, SINGULAER)
    THEN
      BEGIN               (*ARBEITSRAUM-BESCHRAENKUNG*)
        TRANS_ERR := TE_CA_QUAD;
        GOTO 99;
      END;
    (*T35-REF: project: the result stays in the domain (domain.rs check_oat_result) *)
    IF NOT (IM_BEREICH (O * RAD_TO_DEG, ANGLE_MAX_DEG) AND IM_BEREICH (A * RAD_TO_DEG, ANGLE_MAX_DEG)
            AND IM_BEREICH (T * RAD_TO_DEG, ANGLE_MAX_DEG)) THEN
      BEGIN
        TRANS_ERR := TE_DOMAENE;
        GOTO 99;
      END;

    SINCOS_EXPORT.SIN1 := SIN_G1;
    SINCOS_EXPORT.SIN2 := SIN_G2;
    SINCOS_EXPORT.SIN3 := SIN_G3;
    SINCOS_EXPORT.COS1 := COS_G1;
    SINCOS_EXPORT.COS2 := COS_G2;
    SINCOS_EXPORT.COS3 := COS_G3;
    SINCOS_EXPORT.WIN1 := G1;
    SINCOS_EXPORT.WIN2 := G2;
    SINCOS_EXPORT.WIN3 := G23;

    (*T35-REF: THE SEED ADDS X0,Y0,Z0; THE BASE FRAME RKSYS HOLDS THEM *)
    RK[1] := A0E.POS.V1;
    RK[2] := A0E.POS.V2;
    RK[3] := A0E.POS.V3;

    RK[4] := O * RAD_TO_DEG;
    RK[5] := A * RAD_TO_DEG;
    RK[6] := T * RAD_TO_DEG;

    FOR I:=7 TO N DO
      RK[I]:=MK[I];

    TRANS_ERR := TE_OK;

99:      (*FEHLER-AUSSPRUNG*)
    T35.TRANS_ERR := TRANS_ERR;
  END;     (*OF WITH*)
END;     (*OF VTRANP35*)

(*T35-REF: the skeleton's unwrapping and ENTKOPPLUNG of RTRANP35 as one    *)
(* function (trafo.rs to_machine), because the nearest-solution rule       *)
(* (T35_NEAR) measures every solution in machine axes: the DH joint values *)
(* GEL unwrapped to the old ones G_ALT, then decoupled, the coupled MK3,   *)
(* MK5, MK6 brought near the old MK_ALT + Z, then the zero offsets Z       *)
(* removed (all RAD; MK_ALT and the result without Z, as trafo.rs). MK6 is *)
(* formed after MK5 has been unwrapped (trafo.rs decouple); the skeleton   *)
(* forms it before, which moves G6 by F3*360 degrees whenever MK5 wraps.   *)
FUNCTION ZU_MASCHINE (CONSTREF G :TTRAFO_GLOBAL; CONST GEL, G_ALT, MK_ALT :TGELENK) :TGELENK;
VAR PM, G1, G2, G3, G4, G5, G6 :REAL;
    MK :TGELENK;
    I :INTEGER;
BEGIN
  WITH G DO
  BEGIN
    (* GELENKWINKEL IM BEREICH DER ALTEN WERTE, -N*PI .. +M*PI *)
    G1 := UNWRAP_NEAR (GEL[1], G_ALT[1]);
    G2 := UNWRAP_NEAR (GEL[2], G_ALT[2]);
    G3 := UNWRAP_NEAR (GEL[3], G_ALT[3]);
    G4 := UNWRAP_NEAR (GEL[4], G_ALT[4]);
    G5 := UNWRAP_NEAR (GEL[5], G_ALT[5]);
    G6 := UNWRAP_NEAR (GEL[6], G_ALT[6]);

    (*--- ENTKOPPLUNG DER ACHSEN ---*)
    (* GEKOPPELTE ACHSEN IN DEN BEREICH DER ALTEN WERTE BRINGEN.        *)
    PM := PM_1;
    MK[1] := PM*G1;
    MK[2] := PM*G2;
    MK[3] := UNWRAP_NEAR (PM*G3 - KOPPL.F4*MK[2], MK_ALT[3] + ZERO_OFS[3]);
    MK[4] := PM*G4;
    MK[5] := UNWRAP_NEAR (PM*G5 - KOPPL.F1*MK[4], MK_ALT[5] + ZERO_OFS[5]);
    MK[6] := UNWRAP_NEAR (PM*G6 - KOPPL.F2*MK[4] - KOPPL.F3*MK[5], MK_ALT[6] + ZERO_OFS[6]);
    (* NULLPUNKTE ABZIEHEN *)
    FOR I := 1 TO 6 DO
      MK[I] := MK[I] - ZERO_OFS[I];
  END;
  ZU_MASCHINE := MK;
END;

(*+++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++*)
PROCEDURE RTRANP35 (VAR RK,MK :REALFELD; KIN :BYTE); CDECL; PUBLIC NAME 'RTRANP35';
(*+++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++*)

LABEL 99;

VAR I :INTEGER;                 (*T35-REF: seed "FAST INTEGER"*)
    N, CODE, ITER :INTEGER;

    PM,
    OO, AA, TT,                 (*RAUM-KOORDINATEN*)
    G3_NORM_ALT,
    MK1, MK2, MK3, MK4, MK5, MK6,
    MK1_ALT, MK2_ALT, MK3_ALT,
    MK4_ALT, MK5_ALT, MK6_ALT,  (*ALTE MESS-SYSTEM-WINKEL*)
    RELI :REAL;                 (*EPS_RELI DIESES AUFRUFS*)

    G_ALT,                      (*ALTE WERTE DER GELENKWINKEL*)
    MK_ALT_V,                   (*ALTE MK (RAD) OHNE NULLPUNKTE*)
    MK_NEU :TGELENK;            (*NAECHSTE LOESUNG IN MESS-SYSTEM-WINKELN*)

    R1, R2 :THOMO_TRAMA;        (*TCP IM RKS, FLANSCH IM FUSS-SYSTEM*)
    ERG :REALFELD;              (*T35-REF: MK1..6 DES ERGEBNISSES (GRAD)*)

BEGIN
  (*T35-REF: KIN CHECK BEFORE THE SLOT IS INDEXED *)
  IF (KIN < 1) OR (KIN > MAX_KIN)
  THEN
    BEGIN
      TRANS_ERR := TE_KIN;
      EXIT;
    END;

  WITH TRAFO_GLOBAL[KIN] ,ARM DO
{2.1} BEGIN
    IF RTYP <> RTYP_T35
    THEN
      BEGIN
        TRANS_ERR := TE_NICHT_INIT;
        GOTO 99;
      END;
    N := ACHSANZAHL (TRAFO_GLOBAL[KIN]);
    FOR I := 1 TO N DO
      IF NOT FINITE_R (RK[I]) THEN
        BEGIN
          TRANS_ERR := TE_NICHT_ENDLICH;
          GOTO 99;
        END;
    FOR I := 1 TO 6 DO
      IF NOT FINITE_R (MK[I]) THEN
        BEGIN
          TRANS_ERR := TE_NICHT_ENDLICH;
          GOTO 99;
        END;
    IF NOT DOMAENE_RTRAN (TRAFO_GLOBAL[KIN], RK, MK) THEN
      BEGIN
        TRANS_ERR := TE_DOMAENE;
        GOTO 99;
      END;

    (*T35-REF: DIE ALTEN WERTE MIT DEN NULLPUNKTEN, MK+Z (trafo.rs couple) *)
    MK1_ALT := MK[1] * DEG_TO_RAD + ZERO_OFS[1];
    MK2_ALT := MK[2] * DEG_TO_RAD + ZERO_OFS[2];
    MK3_ALT := MK[3] * DEG_TO_RAD + ZERO_OFS[3];
    MK4_ALT := MK[4] * DEG_TO_RAD + ZERO_OFS[4];
    MK5_ALT := MK[5] * DEG_TO_RAD + ZERO_OFS[5];
    MK6_ALT := MK[6] * DEG_TO_RAD + ZERO_OFS[6];

    (* ALTE GELENKWINKEL UND ENTKOPPLUNG DER ACHSEN *)
    PM := PM_1;
    G_ALT[1] := PM * MK1_ALT;
    G_ALT[2] := PM * MK2_ALT;
    G_ALT[3] := PM * (MK3_ALT + KOPPL.F4*MK2_ALT);
    G_ALT[4] := PM * MK4_ALT;
    G_ALT[5] := PM * (MK5_ALT + KOPPL.F1*MK4_ALT);
    G_ALT[6] := PM * (MK6_ALT + KOPPL.F2*MK4_ALT + KOPPL.F3*MK5_ALT);

    (* G3_ALT AUF +-180 NORMIEREN: DIE TOLERANZ DER SEITE DES ALTEN ELLBOGENS *)
    G3_NORM_ALT := NORMALISE (G_ALT[3]);
    IF (G3_NORM_ALT > 0.0) AND (G3_NORM_ALT < PI_D)
    THEN RELI := EPS_AUSGESTRECKT
    ELSE RELI := EPS_EINGEKLAFFT;

    (* WINKEL -> RAD *)
    OO := RK[4] * DEG_TO_RAD;
    AA := RK[5] * DEG_TO_RAD;
    TT := RK[6] * DEG_TO_RAD;

    (* FLANSCH = I_RKSYS * TCP * IG_MATRIX *)
    R1.ORI := ROT_OAT (OO, AA, TT);
    R1.POS := VEC3 (RK[1], RK[2], RK[3]);
    R2 := FRAME_MUL (FRAME_MUL (I_RKSYS, R1), IG_MATRIX);

    (* INVERSE KINEMATIK: DIE NAECHSTE LOESUNG (trafo.rs nearest_solution, *)
    (* T35_NEAR), UNWRAPPED AND DECOUPLED (ZU_MASCHINE, ZERO OFFSETS        *)
    (* REMOVED), MEASURED AGAINST THE OLD MK WITHOUT THEM: CODES 2, 3, 4, 6 *)
    FOR I := 1 TO 6 DO
      MK_ALT_V[I] := MK[I] * DEG_TO_RAD;
    CODE := NAECHSTE_LOESUNG (TRAFO_GLOBAL[KIN], R2, G_ALT, MK_ALT_V, MK_NEU, ITER);
    IF CODE <> TE_OK
    THEN
      BEGIN
        TRANS_ERR := CODE;
        GOTO 99;
      END;
    MK1 := MK_NEU[1];
    MK2 := MK_NEU[2];
    MK3 := MK_NEU[3];
    MK4 := MK_NEU[4];
    MK5 := MK_NEU[5];
    MK6 := MK_NEU[6];

    (* RAD -> WINKEL (THE ZERO OFFSETS ARE REMOVED BY ZU_MASCHINE, trafo.rs   *)
    (* decouple); T35-REF: project: the result stays in the domain           *)
    (* (domain.rs check_result), else 14 and MK untouched                    *)
    ERG[1] := MK1 * RAD_TO_DEG;
    ERG[2] := MK2 * RAD_TO_DEG;
    ERG[3] := MK3 * RAD_TO_DEG;
    ERG[4] := MK4 * RAD_TO_DEG;
    ERG[5] := MK5 * RAD_TO_DEG;
    ERG[6] := MK6 * RAD_TO_DEG;
    IF NOT ACHSEN_IM_BEREICH (TRAFO_GLOBAL[KIN], ERG) THEN
      BEGIN
        TRANS_ERR := TE_DOMAENE;
        GOTO 99;
      END;
    FOR I := 1 TO 6 DO
      MK[I] := ERG[I];

    FOR I:=7 TO N DO
      MK[I] := RK[I];

    IK_ITER := ITER;
    EPS_RELI := RELI;
    TRANS_ERR := TE_OK;

99:      (*FEHLER-AUSSPRUNG*)
    T35.TRANS_ERR := TRANS_ERR;
  END;     (*OF WITH*)
END;     (*OF RTRANP35*)

(* trafo.rs validate_tran                                                   *)
FUNCTION TRAN_GUELTIG (CONSTREF T :TTRAN) :BOOLEAN;
VAR I :INTEGER;
BEGIN
  TRAN_GUELTIG := FALSE;
  IF (T.RTYP <> RTYP_T35) OR ((T.RESERV1_BYTE <> 1) AND (T.RESERV1_BYTE <> -1)) THEN EXIT;
  IF (T.RESERV2_BYTE < AXANZ_MIN) OR (T.RESERV2_BYTE > MAX_ACHS) THEN EXIT;
  FOR I := 1 TO MAX_ARMLANG DO
    IF NOT FINITE_R (T.ACHS_LANG.VEC[I]) THEN EXIT;
  FOR I := 1 TO 7 DO
    IF T.ACHS_LANG.VEC[I] < 0.0 THEN EXIT;
  IF T.ACHS_LANG.L8 <> 0.0 THEN EXIT;
  IF (T.ACHS_LANG.L2 <= 0.0)
     OR (T.ACHS_LANG.L4*T.ACHS_LANG.L4 + T.ACHS_LANG.L5*T.ACHS_LANG.L5 <= 0.0) THEN EXIT;
  FOR I := 1 TO MAX_ARMLANG DO
    IF NOT FINITE_R (T.KOPPL_FAKTOR.VEC[I]) THEN EXIT;
  FOR I := 5 TO MAX_ARMLANG DO
    IF T.KOPPL_FAKTOR.VEC[I] <> 0.0 THEN EXIT;
  FOR I := 1 TO 6 DO
    IF NOT (FINITE_R (T.RK_OFFSET[I]) AND FINITE_R (T.FLANSCH_KORR[I])) THEN EXIT;
  TRAN_GUELTIG := TRUE;
END;

(*+++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++*)
PROCEDURE TRAFO_INIT35 (CONSTREF TRAN :TTRAN; KIN :BYTE); CDECL; PUBLIC NAME 'TRAFO_INIT35';
(*+++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++*)
(* T35-REF: project. Validates TRAN and fills the slot from it (matrices,   *)
(* case 34, default tolerances), trafo.rs trafo_init35. On error the slot   *)
(* is left untouched and only the global TRANS_ERR is set, as in Rust.      *)
VAR S :TTRAFO_GLOBAL;
    BASIS, WERKZEUG :THOMO_TRAMA;
    OO, AA, TT :REAL;
BEGIN
  IF (KIN < 1) OR (KIN > MAX_KIN)
  THEN
    BEGIN
      TRANS_ERR := TE_KIN;
      EXIT;
    END;
  IF NOT TRAN_GUELTIG (TRAN)
  THEN
    BEGIN
      TRANS_ERR := TE_MASCHINENDATEN;
      EXIT;
    END;
  IF NOT DOMAENE_TRAN (TRAN)
  THEN
    BEGIN
      TRANS_ERR := TE_DOMAENE;
      EXIT;
    END;
  FILLCHAR (S, SIZEOF (S), 0);
  WITH S DO
  BEGIN
    GK_ERLAUBT := TRAN.GK_ERLAUBT;
    AXANZ := TRAN.RESERV2_BYTE;
    ARM := TRAN.ACHS_LANG;
    KOPPL := TRAN.KOPPL_FAKTOR;

    (* BASIS: RK_OFFSET *)
    OO := TRAN.RK_OFFSET[4] * DEG_TO_RAD;
    AA := TRAN.RK_OFFSET[5] * DEG_TO_RAD;
    TT := TRAN.RK_OFFSET[6] * DEG_TO_RAD;
    X0 := TRAN.RK_OFFSET[1];
    Y0 := TRAN.RK_OFFSET[2];
    Z0 := TRAN.RK_OFFSET[3];
    O10 := OO;
    O20 := AA;
    O30 := TT;
    SICO.SIN1 := SIN_R (OO);
    SICO.SIN2 := SIN_R (AA);
    SICO.SIN3 := SIN_R (TT);
    SICO.COS1 := COS_R (OO);
    SICO.COS2 := COS_R (AA);
    SICO.COS3 := COS_R (TT);
    SICO.WIN1 := OO;
    SICO.WIN2 := AA;
    SICO.WIN3 := TT;
    BASIS.ORI := ROT_OAT (OO, AA, TT);
    BASIS.POS := VEC3 (TRAN.RK_OFFSET[1], TRAN.RK_OFFSET[2], TRAN.RK_OFFSET[3]);
    RKSYS := BASIS;
    I_RKSYS := FRAME_INV (BASIS);
    RKSYS_VEC := TRAN.RK_OFFSET;
    RKS_SA := SIN_R (AA);
    RKS_CA := COS_R (AA);

    (* WERKZEUG: FLANSCH_KORR *)
    WERKZEUG.ORI := ROT_OAT (TRAN.FLANSCH_KORR[4] * DEG_TO_RAD,
                             TRAN.FLANSCH_KORR[5] * DEG_TO_RAD,
                             TRAN.FLANSCH_KORR[6] * DEG_TO_RAD);
    WERKZEUG.POS := VEC3 (TRAN.FLANSCH_KORR[1], TRAN.FLANSCH_KORR[2], TRAN.FLANSCH_KORR[3]);
    G_MATRIX := WERKZEUG;
    IG_MATRIX := FRAME_INV (WERKZEUG);

    (* CASE 34 *)
    L56 := SQRT (TRAN.ACHS_LANG.L4*TRAN.ACHS_LANG.L4 + TRAN.ACHS_LANG.L5*TRAN.ACHS_LANG.L5);
    L2Q := TRAN.ACHS_LANG.L2*TRAN.ACHS_LANG.L2;
    L3Q := L56*L56;
    L2_MAL_2 := 2.0*TRAN.ACHS_LANG.L2;
    PM_1 := TRAN.RESERV1_BYTE;
    EPS_LHW := DEFAULT_EPS_LHW;
    EPS_RELI := DEFAULT_EPS_AUSGESTRECKT;
    EPS_EINGEKLAFFT := DEFAULT_EPS_EINGEKLAFFT;
    EPS_AUSGESTRECKT := DEFAULT_EPS_AUSGESTRECKT;
    TOL_POS := DEFAULT_TOL_POS;
    EPS_WRIST := DEFAULT_EPS_WRIST;
    EPS_AXIS1 := DEFAULT_EPS_AXIS1;
    EPS_AXIS2 := DEFAULT_EPS_AXIS2;
    EPS_CA := DEFAULT_EPS_CA;
    GAMMA := ATAN2_R (TRAN.ACHS_LANG.L4, TRAN.ACHS_LANG.L5);
    R_WRIST := TRAN.ACHS_LANG.L7 + 2.0*TRAN.ACHS_LANG.L6;
    MAX_ITER := DEFAULT_MAX_ITER;
    IK_ITER := 0;
    RTYP := RTYP_T35;
  END;
  TRAFO_GLOBAL[KIN] := S;
  TRANS_ERR := TE_OK;
END;     (*OF TRAFO_INIT35*)

(*+++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++*)
FUNCTION SET_LIMITS35 (CONSTREF LIM :TLIMITS35; KIN :BYTE) :INTEGER; CDECL; PUBLIC NAME 'SET_LIMITS35';
(*+++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++*)
(* T35-REF: project, trafo.rs set_limits: every tolerance finite and > 0,   *)
(* MAX_ITER in 1..MAX_ITER_LIMIT, else 10 and the slot untouched.           *)

  FUNCTION POS_ENDLICH (X :REAL) :BOOLEAN;
  BEGIN
    POS_ENDLICH := FINITE_R (X) AND (X > 0.0);
  END;

BEGIN
  IF (KIN < 1) OR (KIN > MAX_KIN)
  THEN
    BEGIN
      SET_LIMITS35 := TE_KIN;
      EXIT;
    END;
  WITH TRAFO_GLOBAL[KIN] DO
  BEGIN
    IF RTYP <> RTYP_T35
    THEN
      BEGIN
        SET_LIMITS35 := TE_NICHT_INIT;
        EXIT;
      END;
    IF NOT (POS_ENDLICH (LIM.TOL_POS) AND POS_ENDLICH (LIM.EPS_WRIST)
            AND POS_ENDLICH (LIM.EPS_AXIS1) AND POS_ENDLICH (LIM.EPS_AXIS2)
            AND POS_ENDLICH (LIM.EPS_AUSGESTRECKT) AND POS_ENDLICH (LIM.EPS_EINGEKLAFFT)
            AND POS_ENDLICH (LIM.EPS_CA))
       OR (LIM.MAX_ITER < 1) OR (LIM.MAX_ITER > MAX_ITER_LIMIT)
    THEN
      BEGIN
        SET_LIMITS35 := TE_MASCHINENDATEN;
        EXIT;
      END;
    TOL_POS := LIM.TOL_POS;
    EPS_WRIST := LIM.EPS_WRIST;
    EPS_AXIS1 := LIM.EPS_AXIS1;
    EPS_AXIS2 := LIM.EPS_AXIS2;
    EPS_AUSGESTRECKT := LIM.EPS_AUSGESTRECKT;
    EPS_EINGEKLAFFT := LIM.EPS_EINGEKLAFFT;
    EPS_CA := LIM.EPS_CA;
    MAX_ITER := LIM.MAX_ITER;
  END;
  SET_LIMITS35 := TE_OK;
END;     (*OF SET_LIMITS35*)

(*+++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++*)
FUNCTION SET_ZERO35 (CONSTREF Z :TZERO35; KIN :BYTE) :INTEGER; CDECL; PUBLIC NAME 'SET_ZERO35';
(*+++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++++*)
(* T35-REF: project, trafo.rs set_zero_offsets: every offset finite and    *)
(* within +-MAX_ZERO_OFFSET_DEG, else 10 and the slot untouched.            *)
VAR I :INTEGER;
BEGIN
  IF (KIN < 1) OR (KIN > MAX_KIN)
  THEN
    BEGIN
      SET_ZERO35 := TE_KIN;
      EXIT;
    END;
  WITH TRAFO_GLOBAL[KIN] DO
  BEGIN
    IF RTYP <> RTYP_T35
    THEN
      BEGIN
        SET_ZERO35 := TE_NICHT_INIT;
        EXIT;
      END;
    FOR I := 1 TO 6 DO
      IF NOT (FINITE_R (Z[I]) AND (ABS (Z[I]) <= MAX_ZERO_OFFSET_DEG)) THEN
        BEGIN
          SET_ZERO35 := TE_MASCHINENDATEN;
          EXIT;
        END;
    FOR I := 1 TO 6 DO
      ZERO_OFS[I] := Z[I] * DEG_TO_RAD;
  END;
  SET_ZERO35 := TE_OK;
END;     (*OF SET_ZERO35*)

END.
