(*============================================================================*)
(* T35: Bosch rho3 transformation 35 (PIAP 120/150 kg robot), Pascal          *)
(* reference, phase 1: the declarations of the Bosch e-mail (appendix 2 of    *)
(* the 1996 PIAP report, shared/seed/000_9b998a29b8207d38.txt) and ARC_TAN.   *)
(*                                                                            *)
(* Compiler: Free Pascal 3.2, DEFAULT mode (no $MODE), built with             *)
(*   fpc -Cr -Co ...   (see Makefile and README.md).                          *)
(* The seed's text is kept as verbatim as FPC 3.2 allows; every change is     *)
(* marked "T35-REF:" and listed in README.md, "Deviations from the seed   *)
(* text".                                                                     *)
(*                                                                            *)
(* ABI (t35-spec.md, par. 2): {$PACKRECORDS C}, REAL = Double (8 bytes),      *)
(* INTEGER = SmallInt (2), BYTE = -128..127 (1), WORD = -32768..32767 (2),   *)
(* BOOLEAN = 1 byte. The layout is pinned by crates/rho3-trafo/src/layout.rs  *)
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
      IK_ITER :INTEGER); (*ITERATIONS USED BY THE LAST RTRAN                  *)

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
(* T35-REF: PLACE OF VTRANP35 (phase 2, not implemented yet):               *)
(*   PROCEDURE VTRANP35 (VAR MK,RK :REALFELD; KIN :BYTE); CDECL;            *)
(* T35-REF: PLACE OF RTRANP35 (phase 2, not implemented yet):               *)
(*   PROCEDURE RTRANP35 (VAR RK,MK :REALFELD; KIN :BYTE); CDECL;            *)
(* T35-REF: PLACE OF TRAFO_INIT35 (phase 2, project's init entry point):    *)
(*   PROCEDURE TRAFO_INIT35 (CONST TRAN :TTRAN; KIN :BYTE); CDECL;          *)
(*==========================================================================*)

IMPLEMENTATION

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
          ARC_TAN := ARCTAN (Z/N);
        {2.1.1} END
        ELSE
          {2.1.2} BEGIN
            IF Z > 0.0
            THEN
              {2.1.2.1} BEGIN
                ARC_TAN := ARCTAN (Z/N) + PI_;
              {2.1.2.1} END
              ELSE
                {2.1.2.2} BEGIN   (*T35-REF: seed ".1.2.2}": OCR lost "{2" *)
                  ARC_TAN := ARCTAN (Z/N) - PI_;
                {2.1.2.2} END;
            {2.1.2} END;
          {2.1} END
        ELSE
          {2.2} BEGIN
            IF ABS(Z) > EPS_ARC
            THEN
              {2.2.1} BEGIN
                IF Z > 0.0
                THEN ARC_TAN := PI_HALBE
                ELSE ARC_TAN := -PI_HALBE
              {2.2.1} END
              ELSE
                {2.2.2} BEGIN
                  ARC_TAN := 0.0;
                {2.2.2} END
            {2.2} END;
          {2} END;      (* VON ARC_TAN *)

(*==========================================================================*)
(* T35-REF: PLACE OF THE BODIES OF VTRANP35, RTRANP35 AND TRAFO_INIT35      *)
(* (phase 2). Known adaptations of the skeletons, see README.md:            *)
(*   "VAR I :FAST INTEGER" -> "VAR I :INTEGER";                             *)
(*   "WITH TRAF0_GLOBAL[KIN]" -> "WITH TRAFO_GLOBAL[KIN]";                  *)
(*   "TRF_CNT := TRF_CNT+1" -> explicit wrap 32767 -> -32768 (-Co is on);   *)
(*   truncated "GRAD_36" -> "GRAD_360"; "EXPORT" -> CDECL + PUBLIC NAME.    *)
(*==========================================================================*)

END.
