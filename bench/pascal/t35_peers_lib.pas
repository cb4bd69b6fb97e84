(*============================================================================*)
(* t35_peers_lib: the Pascal reference (pascal_ref/t35.pas) as a shared       *)
(* library for the bench/peers.sh C harness (bench/c/peers_t35.c): the same   *)
(* C entry points as librho3_trafo, and TRANS_ERR through PEERS_TRANS_ERR     *)
(* (a Free Pascal library exports procedures and functions only). Built      *)
(* twice by bench/Makefile: with the reference's own FPCFLAGS and with -O3.   *)
(*============================================================================*)
LIBRARY T35_PEERS_LIB;

USES MATH, T35;

FUNCTION PEERS_TRANS_ERR :INTEGER; CDECL;
BEGIN
  PEERS_TRANS_ERR := T35.TRANS_ERR;
END;

EXPORTS
  VTRANP35 NAME 'VTRANP35',
  RTRANP35 NAME 'RTRANP35',
  TRAFO_INIT35 NAME 'TRAFO_INIT35',
  PEERS_TRANS_ERR NAME 'PEERS_TRANS_ERR';

BEGIN
  (* As the golden driver: IEEE results (NaN, Inf) instead of FPU exceptions. *)
  SETEXCEPTIONMASK ([EXINVALIDOP, EXDENORMALIZED, EXZERODIVIDE, EXOVERFLOW,
                     EXUNDERFLOW, EXPRECISION]);
END.
