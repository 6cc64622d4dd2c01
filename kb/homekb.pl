/*  homekb.pl -- loads homekb's Prolog side; the file homekb.kb.prolog consults.

    Modules, one concern each:

      homekb_prefixes   the knowrob: and homekb: prefixes
      homekb_mirror     applying the KB's change batches to rdf_db and to the
                        derived-triple store; insertion order
      knowrob_compat    rdf_has/3, rdf_triple/3, rdfs_subproperty_of/2,
                        rdfs_individual_of/2, owl_individual_of/2, and the
                        computable_triple/3 hook
      homekb_maps       object_dimensions/4, map_root_objects/2,
                        map_child_objects/2, map_object_label/2
      knowrob_storage   storagePlaceFor/2, storagePlaceForBecause/3
      homekb_user       the module user queries run in (read-only mirror)
      homekb_query      run_query/5: parse, expand, run with limits, encode

    Standalone use, for Prolog developers:

        swipl kb/homekb.pl
        ?- homekb_mirror:mirror_apply_file('changes.nq', N),
           homekb_user:rdf_has(knowrob:'Drawer13', P, O).
*/

:- module(homekb, []).

:- use_module(homekb_prefixes).
:- use_module(homekb_mirror).
:- use_module(knowrob_compat).
:- use_module(homekb_maps).
:- use_module(knowrob_storage).
:- use_module(homekb_user).
:- use_module(homekb_query).
